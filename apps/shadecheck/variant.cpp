#include "variant.h"

#include <variant>

namespace shadecheck {

const char* variantName(Variant v) {
    switch (v) {
        case Variant::asWritten:
            return "as written";
        case Variant::gouraud:
            return "gouraud";
        case Variant::phong:
            return "phong";
    }
    return "?";
}

Case caseForVariant(const Case& c, Variant v) {
    Case drawn = c;
    if (v == Variant::gouraud) drawn.render.shadeModel = ShadeModel::smooth;
    if (v == Variant::phong) drawn.render.shadeModel = ShadeModel::phong;
    return drawn;
}

bool hasInterpolationVariants(const Case& c) {
    if (!c.render.lighting || c.expect != Expectation::pass) return false;
    bool mesh = false;
    for (const Object& o : c.objects) {
        if (o.normalMap) return false;
        mesh = mesh || std::holds_alternative<Torus>(o.shape) ||
               std::holds_alternative<Sphere>(o.shape) ||
               std::holds_alternative<PlaneGrid>(o.shape);
    }
    return mesh;
}

}  // namespace shadecheck
