// The exact surfaces the analytic renderer casts against, each in its own object space: where a
// ray meets one, and the surface's frame (normal and texture coordinates) at a point on it.
#pragma once

#include <limits>
#include <optional>

#include "case.h"

namespace shadecheck {

// Where a ray o + t d meets a shape, in the shape's object space.
struct ShapeHit {
    double t = 0.0;  // the ray's parameter (d need not be unit length)
    Vec3d pObject;
};

// The nearest hit with tMin <= t <= tMax, if any. The torus is solved as its quartic
// (|p|^2 + R1^2 - R2^2)^2 = 4 R1^2 (x^2 + z^2) with every real root isolated between the
// critical points of the polynomial, so a ray that only touches the surface (a double root)
// is reported as a hit at the point of contact, and no NaN can come out.
std::optional<ShapeHit> intersectShape(const Shape& shape, const Vec3d& originObject,
                                       const Vec3d& directionObject, double tMin = 0.0,
                                       double tMax = std::numeric_limits<double>::infinity());

// The surface's own frame at a point on it: the exact unit normal and the texture
// coordinates of its parametrization (the ones geometry.cpp gives the tessellation).
struct SurfaceFrame {
    Vec3d nObject;
    Vec2d texcoord;  // each in [0, 1)  (quads and planes: [0, 1] across the rectangle)
};
SurfaceFrame surfaceAt(const Shape& shape, const Vec3d& pObject);

}  // namespace shadecheck
