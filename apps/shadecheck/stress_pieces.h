// The random pieces stress scenes are made of (stress_scenes.cpp makes ordinary scenes of
// them, stress_extremes.cpp bends them to extremes). Every number is on a grid of a power of
// two, or k / 255 for a texel's color, so the case file writes it short and exactly, and no
// texel lies on a rounding tie.
#pragma once

#include <string>
#include <vector>

#include "case.h"
#include "stress_random.h"

namespace shadecheck::stress {

// RGB each on a 1/64 grid in [lo, hi], alpha 1.
Vec4d color(SceneRandom& r, double lo, double hi);
// A texel's color: each channel k / 255 (an exact byte), alpha 1 or a byte.
Vec4d byteColor(SceneRandom& r);
// A unit-free direction on a 1/8 grid, never 0.
Vec3d direction(SceneRandom& r);
// A perspective camera at `distance` from `center`, from a random direction at most 60
// degrees above or below the horizon (up is +y, never parallel to the view).
Camera cameraAround(SceneRandom& r, const Vec3d& center, double distance);
// Light `index`: directional or positional, in eye or world space, maybe a spot.
Light randomLight(SceneRandom& r, int index);
Material randomMaterial(SceneRandom& r);
// A checker, a 2x2 (or 1-wide) gradient, or one of `files`; any filter, wrap, format,
// alignment and environment mode.
Texture randomTexture(SceneRandom& r, const std::vector<std::string>& files);
// A torus, sphere, quad or plane of a few hundred triangles at most, placed near the origin.
Object randomObject(SceneRandom& r, const std::vector<std::string>& files);
// An image of 32..96 pixels a side, a random camera, lighting mostly on with 1..3 lights,
// 1..2 objects: the scene every family starts from.
Case ordinaryScene(SceneRandom& r, const std::vector<std::string>& files);

}  // namespace shadecheck::stress
