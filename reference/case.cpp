#include "case.h"

#include <cmath>
#include <glm/ext/matrix_transform.hpp>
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

glm::dmat4 Transform::worldFromObject() const {
    // glRotate's matrix (GL 2.1 section 2.11.2) about the normalized axis u, entry by entry as
    // the spec prints it (glm::rotate groups the products otherwise, which moves a rounding).
    Vec3d u = normalize(rotateAxis);
    double angle = rotateDegrees * std::numbers::pi / 180.0;
    double c = std::cos(angle), s = std::sin(angle), k = 1.0 - c;
    glm::dmat4 r(1.0);  // r[column][row]
    r[0][0] = u.x * u.x * k + c;
    r[1][0] = u.x * u.y * k - u.z * s;
    r[2][0] = u.x * u.z * k + u.y * s;
    r[0][1] = u.y * u.x * k + u.z * s;
    r[1][1] = u.y * u.y * k + c;
    r[2][1] = u.y * u.z * k - u.x * s;
    r[0][2] = u.x * u.z * k - u.y * s;
    r[1][2] = u.y * u.z * k + u.x * s;
    r[2][2] = u.z * u.z * k + c;
    return glm::translate(glm::dmat4(1.0), toGlm(translate)) * r *
           glm::scale(glm::dmat4(1.0), toGlm(scale));
}

}  // namespace shadecheck
