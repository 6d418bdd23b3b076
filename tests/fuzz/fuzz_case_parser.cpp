// libFuzzer target: the case parser (parseCaseText) on any text. Beyond "no crash": a case
// it accepts keeps the documented limits (docs/cases.md, case_limits.h), and every problem
// of a case it rejects is located inside the text it was given.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "case_limits.h"
#include "case_parser.h"

namespace {

constexpr const char* kPath = "fuzz.toml";

// Lines as an editor counts them: a last line without its newline still counts.
std::size_t lineCount(const std::string& text) {
    std::size_t lines = 0;
    for (char ch : text) lines += ch == '\n';
    return lines + (!text.empty() && text.back() != '\n');
}

// The bytes of line `line` (1-based), without its newline; 0 past the end.
std::size_t lineLength(const std::string& text, std::size_t line) {
    std::size_t begin = 0;
    for (std::size_t l = 1; l < line; ++l) {
        begin = text.find('\n', begin);
        if (begin == std::string::npos) return 0;
        ++begin;
    }
    const std::size_t end = text.find('\n', begin);
    return (end == std::string::npos ? text.size() : end) - begin;
}

// line >= 1, column >= 1, at most one line past the last, and at most one column past the
// end of its line (toml++ counts columns in code points, never more than the bytes).
bool locatedInside(const shadecheck::Error& e, const std::string& text) {
    if (e.message.empty() || !e.location || e.location->file != kPath) return false;
    const int line = e.location->line;
    const int column = e.location->column;
    if (line < 1 || column < 1) return false;
    const auto l = static_cast<std::size_t>(line);
    if (l > lineCount(text) + 1) return false;
    if (static_cast<std::size_t>(column) > lineLength(text, l) + 1) return false;
    for (const shadecheck::Error& f : e.further)
        if (!locatedInside(f, text)) return false;
    return true;
}

// docs/cases.md, "Limits": every number at most 1e6 in magnitude (so finite).
struct Small {
    bool operator()(double v) const {
        return std::isfinite(v) && std::abs(v) <= shadecheck::kMaxMagnitude;
    }
    bool operator()(const shadecheck::Vec2d& v) const { return (*this)(v.x) && (*this)(v.y); }
    bool operator()(const shadecheck::Vec3d& v) const {
        return (*this)(v.x) && (*this)(v.y) && (*this)(v.z);
    }
    bool operator()(const shadecheck::Vec4d& v) const {
        return (*this)(v.x) && (*this)(v.y) && (*this)(v.z) && (*this)(v.w);
    }
    bool operator()(const shadecheck::Material& m) const {
        return (*this)(m.ambient) && (*this)(m.diffuse) && (*this)(m.specular) &&
               (*this)(m.emission) && (*this)(m.shininess);
    }
    bool operator()(const shadecheck::Light& l) const {
        return (*this)(l.position) && (*this)(l.ambient) && (*this)(l.diffuse) &&
               (*this)(l.specular) && (*this)(l.spotDirection) && (*this)(l.constantAttenuation) &&
               (*this)(l.linearAttenuation) && (*this)(l.quadraticAttenuation);
    }
    bool operator()(const shadecheck::Perspective& p) const {
        return (*this)(p.near) && (*this)(p.far);
    }
    bool operator()(const shadecheck::Orthographic& o) const {
        return (*this)(o.left) && (*this)(o.right) && (*this)(o.bottom) && (*this)(o.top) &&
               (*this)(o.near) && (*this)(o.far);
    }
    bool operator()(const shadecheck::Torus& t) const { return (*this)(t.R1) && (*this)(t.R2); }
    bool operator()(const shadecheck::Sphere& s) const { return (*this)(s.radius); }
    bool operator()(const shadecheck::Quad& q) const { return (*this)(q.size); }
    bool operator()(const shadecheck::PlaneGrid& p) const { return (*this)(p.size); }
    bool operator()(const shadecheck::Object& o) const {
        const shadecheck::Transform& t = o.transform;
        return std::visit(*this, o.shape) && (*this)(t.translate) && (*this)(t.rotateAxis) &&
               (*this)(t.scale) && (*this)(o.material) &&
               (!o.backMaterial || (*this)(*o.backMaterial)) && (*this)(o.color) &&
               (*this)(o.texcoordScale) && (*this)(o.texcoordOffset);
    }
};

// docs/cases.md: at most 4096 x 4096 texels.
bool textureFits(const std::optional<shadecheck::Texture>& t) {
    return !t || (t->width >= 1 && t->width <= 4096 && t->height >= 1 && t->height <= 4096);
}

bool keepsLimits(const shadecheck::Case& c) {
    if (!shadecheck::limitBreaches(c).empty()) return false;
    if (c.width < 1 || c.height < 1 || c.objects.empty()) return false;
    if (c.lights.size() > static_cast<std::size_t>(shadecheck::kMaxLights)) return false;
    const Small small;
    if (!small(c.background) || !std::visit(small, c.camera.projection) || !small(c.camera.eye) ||
        !small(c.camera.center) || !small(c.camera.up) || !small(c.lightModel.ambient))
        return false;
    for (const shadecheck::Light& l : c.lights)
        if (!small(l)) return false;
    for (const shadecheck::Object& o : c.objects)
        if (!small(o) || !textureFits(o.texture) || !textureFits(o.normalMap)) return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    shadecheck::Result<shadecheck::Case> c = shadecheck::parseCaseText(text, kPath, "fuzz");
    if (c ? !keepsLimits(*c) : !locatedInside(c.error(), text)) __builtin_trap();
    return 0;
}
