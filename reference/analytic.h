// The analytic renderer: every pixel's ray cast against the exact surfaces (the lecture's
// torus of section 4, the sphere, the quad and the plane), lit per pixel with the exact
// normal. It is the ground truth that tessellation, Gouraud and Phong shading approximate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "analytic_shapes.h"
#include "case.h"
#include "image.h"

namespace shadecheck {

struct AnalyticHit {
    bool hit = false;
    std::size_t object = 0;  // into Case::objects
    Vec3d pObject, nObject;  // nObject: unit length
    Vec3d pWorld, nWorld;    // nWorld: by the inverse transpose, unit length
    Vec2d texcoord;
    double t = 0.0;  // pWorld = originWorld + t directionWorld
};

// The surface a ray shows among c.objects, with tMin <= t <= tMax: with c.render.depthTest
// the hit that passes c.render.depthFunc last in drawing order, distances along the ray
// standing for depths and tMax for the cleared depth (GL_LESS: the nearest, the first
// object on a tie); without it the last object in drawing order that the ray hits at all,
// at its nearest hit.
AnalyticHit castRay(const Case& c, const Vec3d& originWorld, const Vec3d& directionWorld,
                    double tMin = 0.0, double tMax = std::numeric_limits<double>::infinity());

// The case ray-cast through every pixel center (x + 0.5, y + 0.5) between the near and far
// planes, lit per pixel with lightVertex<double>; texturing is not applied. Row 0 is the top.
Image renderAnalytic(const Case& c);

// Which pixels the exact surfaces cover: 1 where the ray through the pixel center, as
// renderAnalytic casts it, hits an object between the near and far planes, else 0; width x
// height entries, row 0 the top, as Image.
std::vector<std::uint8_t> analyticCoverage(const Case& c);

}  // namespace shadecheck
