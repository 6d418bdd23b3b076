// Small vectors, templated on the scalar so that the same formulas run on double (the nominal
// value) and on Interval (the band of conformant values). Matrices are GLM's (transform.h).
#pragma once

#include <cmath>

namespace shadecheck {

template <class T>
struct Vec2 {
    T x{}, y{};
};

template <class T>
struct Vec3 {
    T x{}, y{}, z{};

    Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
    Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
    Vec3 operator-() const { return {-x, -y, -z}; }
    Vec3 operator*(const T& s) const { return {x * s, y * s, z * s}; }
    // Component-wise product: the c1 * c2 of colors in GL 2.1 section 2.14.1.
    Vec3 operator*(const Vec3& o) const { return {x * o.x, y * o.y, z * o.z}; }
    Vec3& operator+=(const Vec3& o) { return *this = *this + o; }
};

template <class T>
struct Vec4 {
    T x{}, y{}, z{}, w{};

    Vec3<T> xyz() const { return {x, y, z}; }
};

using Vec2d = Vec2<double>;
using Vec3d = Vec3<double>;
using Vec4d = Vec4<double>;

template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline double length(const Vec3d& v) {
    return std::sqrt(dot(v, v));
}

// The unit vector in v's direction; the zero vector stays zero (GL leaves it unspecified,
// the reference defines it so that no NaN can appear).
inline Vec3d normalize(const Vec3d& v) {
    double len = length(v);
    return len > 0.0 ? v * (1.0 / len) : Vec3d{};
}

}  // namespace shadecheck
