// The camera's matrices, by the formulas of glFrustum/gluPerspective, glOrtho and gluLookAt
// (GL 2.1 section 2.11.2: GLM's right-handed, -1..1 depth forms), and the viewport transform
// (section 2.11.1).
#pragma once

#include "case.h"

namespace shadecheck {

struct CameraMatrices {
    glm::dmat4 eyeFromWorld;  // the view part of the modelview
    glm::dmat4 clipFromEye;   // the projection
};

CameraMatrices cameraMatrices(const Camera& camera, int width, int height);

// Window coordinates of a clip-space point: x, y in pixels with y up from the bottom row
// (GL's convention), z in [0, 1] for the default depth range; w is 1 / w_clip. Inline:
// called, its result went through memory in parts and was read whole, which stalled triangle
// setup (a third of Setup::primitive's samples).
inline Vec4d windowFromClip(const Vec4d& clip, int width, int height) {
    // Perspective division, then the viewport (0, 0, width, height) and depth range [0, 1]
    // (GL 2.1 section 2.11.1).
    const double invW = 1.0 / clip.w;
    const double xd = clip.x * invW, yd = clip.y * invW, zd = clip.z * invW;
    return {(xd + 1.0) * 0.5 * width, (yd + 1.0) * 0.5 * height, (zd + 1.0) * 0.5, invW};
}

// A light's position and spot direction in eye space, as glLightfv stores them: transformed
// by the modelview current at the call (identity for LightSpace::eye, eyeFromWorld for world).
struct EyeLight {
    Vec4d position;
    Vec3d spotDirection;
};
EyeLight eyeLight(const Light& light, const glm::dmat4& eyeFromWorld);

}  // namespace shadecheck
