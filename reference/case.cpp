#include "case.h"

#include <numbers>

namespace shadecheck {

const std::vector<std::pair<std::string, DepthFunc>>& depthFuncNames() {
    static const std::vector<std::pair<std::string, DepthFunc>> names = {
        {"never", DepthFunc::never},     {"less", DepthFunc::less},
        {"equal", DepthFunc::equal},     {"lequal", DepthFunc::lequal},
        {"greater", DepthFunc::greater}, {"notequal", DepthFunc::notequal},
        {"gequal", DepthFunc::gequal},   {"always", DepthFunc::always}};
    return names;
}

const std::vector<std::pair<std::string, FrontFace>>& frontFaceNames() {
    static const std::vector<std::pair<std::string, FrontFace>> names = {{"ccw", FrontFace::ccw},
                                                                         {"cw", FrontFace::cw}};
    return names;
}

const char* nameOf(DepthFunc f) {
    for (const auto& [name, value] : depthFuncNames())
        if (value == f) return name.c_str();
    return "?";
}

// The depth test (GL 2.1 section 4.1.6): whether a fragment at depth z passes against the
// stored depth.
bool depthPasses(DepthFunc f, double z, double stored) {
    switch (f) {
        case DepthFunc::never:
            return false;
        case DepthFunc::less:
            return z < stored;
        case DepthFunc::equal:
            return z == stored;
        case DepthFunc::lequal:
            return z <= stored;
        case DepthFunc::greater:
            return z > stored;
        case DepthFunc::notequal:
            return z != stored;
        case DepthFunc::gequal:
            return z >= stored;
        case DepthFunc::always:
            return true;
    }
    return false;
}

const char* nameOf(FrontFace f) {
    return f == FrontFace::ccw ? "ccw" : "cw";
}

Light Light::defaults(int index) {
    // GL 2.1 table 2.10: light 0 is white, the others black.
    Light l;
    if (index == 0) {
        l.diffuse = {1.0, 1.0, 1.0, 1.0};
        l.specular = {1.0, 1.0, 1.0, 1.0};
    }
    return l;
}

Mat4 Transform::worldFromObject() const {
    Mat4 t = Mat4::identity();
    t.at(0, 3) = translate.x;
    t.at(1, 3) = translate.y;
    t.at(2, 3) = translate.z;

    // glRotate's matrix (GL 2.1 section 2.11.2), about the normalized axis.
    Mat4 r = Mat4::identity();
    Vec3d u = normalize(rotateAxis);
    double angle = rotateDegrees * std::numbers::pi / 180.0;
    double c = std::cos(angle), s = std::sin(angle), k = 1.0 - c;
    r.at(0, 0) = u.x * u.x * k + c;
    r.at(0, 1) = u.x * u.y * k - u.z * s;
    r.at(0, 2) = u.x * u.z * k + u.y * s;
    r.at(1, 0) = u.y * u.x * k + u.z * s;
    r.at(1, 1) = u.y * u.y * k + c;
    r.at(1, 2) = u.y * u.z * k - u.x * s;
    r.at(2, 0) = u.x * u.z * k - u.y * s;
    r.at(2, 1) = u.y * u.z * k + u.x * s;
    r.at(2, 2) = u.z * u.z * k + c;

    Mat4 sc = Mat4::identity();
    sc.at(0, 0) = scale.x;
    sc.at(1, 1) = scale.y;
    sc.at(2, 2) = scale.z;
    return t * r * sc;
}

}  // namespace shadecheck
