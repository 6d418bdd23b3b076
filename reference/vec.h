// Small vectors and a 4x4 matrix, templated on the scalar so that the same formulas run on
// double (the nominal value) and on Interval (the band of conformant values).
#pragma once

#include <array>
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

// Column-major, as OpenGL stores matrices: m[column][row].
struct Mat4 {
    std::array<std::array<double, 4>, 4> m{};

    static Mat4 identity() {
        Mat4 r;
        for (int i = 0; i < 4; ++i) r.m[i][i] = 1.0;
        return r;
    }
    double& at(int row, int col) { return m[col][row]; }
    double at(int row, int col) const { return m[col][row]; }

    Mat4 operator*(const Mat4& o) const {
        Mat4 r;
        for (int row = 0; row < 4; ++row)
            for (int col = 0; col < 4; ++col) {
                double s = 0.0;
                for (int k = 0; k < 4; ++k) s += at(row, k) * o.at(k, col);
                r.at(row, col) = s;
            }
        return r;
    }
    Vec4d operator*(const Vec4d& v) const {
        auto row = [&](int i) {
            return at(i, 0) * v.x + at(i, 1) * v.y + at(i, 2) * v.z + at(i, 3) * v.w;
        };
        return {row(0), row(1), row(2), row(3)};
    }
    // The upper-left 3x3 applied to a direction.
    Vec3d transformDirection(const Vec3d& d) const {
        return {at(0, 0) * d.x + at(0, 1) * d.y + at(0, 2) * d.z,
                at(1, 0) * d.x + at(1, 1) * d.y + at(1, 2) * d.z,
                at(2, 0) * d.x + at(2, 1) * d.y + at(2, 2) * d.z};
    }
    // Column-major floats, as glLoadMatrixf takes them.
    std::array<float, 16> toFloats() const {
        std::array<float, 16> f{};
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row) f[col * 4 + row] = static_cast<float>(at(row, col));
        return f;
    }
};

// The inverse transpose of the upper-left 3x3: what transforms normals (GL 2.1 section 2.11.3).
Mat4 normalMatrix(const Mat4& m);

}  // namespace shadecheck
