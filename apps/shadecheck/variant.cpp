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

ShadeModel shadeModelOf(const Case& c, Variant v) {
    switch (v) {
        case Variant::asWritten:
            return c.render.shadeModel;
        case Variant::gouraud:
            return ShadeModel::smooth;
        case Variant::phong:
            return ShadeModel::phong;
    }
    return c.render.shadeModel;
}

bool drawsAsWritten(const Case& c, Variant v) {
    return shadeModelOf(c, v) == c.render.shadeModel;
}

Case caseForVariant(const Case& c, Variant v) {
    Case drawn = c;
    drawn.render.shadeModel = shadeModelOf(c, v);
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
