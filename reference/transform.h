// The transforms: GLM's double matrices (glm::dmat4, column-major as OpenGL stores them: m[col]
// [row]) applied to the reference's own vectors. These functions are the one crossing between
// the two vector types (docs/design.md, "GLM and the reference's vectors").
#pragma once

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "vec.h"

namespace shadecheck {

inline glm::dvec3 toGlm(const Vec3d& v) {
    return {v.x, v.y, v.z};
}
inline glm::dvec4 toGlm(const Vec4d& v) {
    return {v.x, v.y, v.z, v.w};
}
inline Vec3d fromGlm(const glm::dvec3& v) {
    return {v.x, v.y, v.z};
}
inline Vec4d fromGlm(const glm::dvec4& v) {
    return {v.x, v.y, v.z, v.w};
}

// m v for homogeneous coordinates.
inline Vec4d transform(const glm::dmat4& m, const Vec4d& v) {
    return fromGlm(m * toGlm(v));
}

// A direction (or, by the normal matrix, a normal): the upper-left 3x3 alone.
inline Vec3d transformDirection(const glm::dmat3& m, const Vec3d& d) {
    return fromGlm(m * toGlm(d));
}
inline Vec3d transformDirection(const glm::dmat4& m, const Vec3d& d) {
    return transformDirection(glm::dmat3(m), d);
}

// An affine matrix applied to a point, (m (p, 1)).xyz: the upper-left 3x3, then the
// translation, in the order of m's rows.
inline Vec3d transformPoint(const glm::dmat4& m, const Vec3d& p) {
    return fromGlm(glm::dmat3(m) * toGlm(p) + glm::dvec3(m[3]));
}

// The inverse transpose of the upper-left 3x3: what transforms normals (GL 2.1 section 2.11.3).
// A singular matrix flattens the object and has none: zero then, so that the normals it
// would give are zero (normalize keeps them so) and no NaN can appear.
inline glm::dmat3 normalMatrix(const glm::dmat4& m) {
    const glm::dmat3 a(m);
    return glm::determinant(a) != 0.0 ? glm::inverseTranspose(a) : glm::dmat3(0.0);
}

}  // namespace shadecheck
