#include "perturbation.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "texels.h"

namespace shadecheck {

namespace {

std::string formatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string formatVector(const std::vector<double>& v) {
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + formatNumber(v[i]);
    return s + ")";
}

// "lights.2.spot_cutoff" -> {"lights", "2", "spot_cutoff"}.
std::vector<std::string> splitKey(const std::string& key) {
    std::vector<std::string> parts;
    std::string part;
    for (char ch : key) {
        if (ch == '.') {
            parts.push_back(part);
            part.clear();
        } else {
            part += ch;
        }
    }
    parts.push_back(part);
    return parts;
}

// A list index written in decimal, below `size`.
Result<std::size_t> indexOf(const std::string& text, std::size_t size, const std::string& what) {
    std::size_t i = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), i);
    if (ec != std::errc() || end != text.data() + text.size())
        return Error{"'" + text + "' is not an index into the case's " + what};
    if (i >= size)
        return Error{"index " + text + " is past the case's " + std::to_string(size) + " " + what};
    return i;
}

// What one perturbation acts on: the case, its profile, and the light or object its key
// names by index.
struct Target {
    const Perturbation& p;
    Case& c;
    PrecisionProfile& precision;
    Light* light = nullptr;
    Object* object = nullptr;
};
using Apply = std::function<Result<std::string>(Target&)>;

// --- Values, each checked as the case file's own key is (docs/cases.md).

Result<double> numberOf(const Perturbation& p, double lo, double hi, const std::string& range) {
    const double* v = std::get_if<double>(&p.value);
    if (!v) return Error{"'" + p.key + "' takes a number"};
    if (!std::isfinite(*v) || *v < lo || *v > hi)
        return Error{"'" + p.key + "' = " + formatNumber(*v) + " is out of range: " + range};
    return *v;
}

// Sets a number and describes the change.
Apply number(double Light::*light, double lo, double hi, std::string range) {
    return [=](Target& t) -> Result<std::string> {
        Result<double> v = numberOf(t.p, lo, hi, range);
        if (!v) return v.error();
        double& target = t.light->*light;
        std::string text = t.p.key + " " + formatNumber(target) + " -> " + formatNumber(*v);
        target = *v;
        return text;
    };
}

// One of a closed set of names, as the case file writes them.
template <class E>
Apply choice(std::function<E*(Target&)> field, std::vector<std::pair<std::string, E>> names) {
    return [=](Target& t) -> Result<std::string> {
        E* target = field(t);
        if (!target) return Error{"'" + t.p.key + "' means nothing in this case"};
        const std::string* v = std::get_if<std::string>(&t.p.value);
        std::string list, old;
        for (const auto& [name, value] : names) {
            list += (list.empty() ? "" : ", ") + ("\"" + name + "\"");
            if (value == *target) old = name;
        }
        for (const auto& [name, value] : names)
            if (v && *v == name) {
                *target = value;
                return t.p.key + " " + old + " -> " + name;
            }
        return Error{"'" + t.p.key + "' takes one of " + list};
    };
}

Apply truth(std::function<bool*(Target&)> field) {
    return [=](Target& t) -> Result<std::string> {
        bool* target = field(t);
        if (!target) return Error{"'" + t.p.key + "' means nothing in this case"};
        const bool* v = std::get_if<bool>(&t.p.value);
        if (!v) return Error{"'" + t.p.key + "' takes true or false"};
        std::string text =
            t.p.key + (*target ? " true" : " false") + " -> " + (*v ? "true" : "false");
        *target = *v;
        return text;
    };
}

// A color: [r, g, b] (alpha 1) or [r, g, b, a].
Apply color(std::function<Vec4d*(Target&)> field) {
    return [=](Target& t) -> Result<std::string> {
        Vec4d* target = field(t);
        if (!target) return Error{"'" + t.p.key + "' means nothing in this case"};
        const auto* v = std::get_if<std::vector<double>>(&t.p.value);
        if (!v || (v->size() != 3 && v->size() != 4))
            return Error{"'" + t.p.key + "' takes a color, [r, g, b] or [r, g, b, a]"};
        Vec4d c{(*v)[0], (*v)[1], (*v)[2], v->size() == 4 ? (*v)[3] : 1.0};
        std::string text = t.p.key + " " +
                           formatVector({target->x, target->y, target->z, target->w}) + " -> " +
                           formatVector({c.x, c.y, c.z, c.w});
        *target = c;
        return text;
    };
}

// --- Render state.

bool* ifDepthTest(Target& t) {
    return t.c.render.depthTest ? &t.c.render.depthTest : nullptr;
}

Result<std::string> provokingVertex(Target& t) {
    // GL's provoking vertex is the last (GL 2.1 section 2.14.7): the reference shades a flat
    // triangle with the other one, as a driver with the wrong convention would.
    using PV = PrecisionProfile::ProvokingVertex;
    PV pv = t.precision.provokingVertex;
    Result<std::string> text =
        choice<PV>([&](Target&) { return &pv; }, {{"first", PV::first}, {"last", PV::last}})(t);
    if (text) t.precision.provokingVertex = pv;
    return text;
}

Result<std::string> viewportFlipY(Target& t) {
    // Applied by renderPerturbedReference (pipeline.h), which mirrors the image: here only checked.
    const bool* v = std::get_if<bool>(&t.p.value);
    if (!v || !*v) return Error{"'" + t.p.key + "' takes true"};
    return std::string("viewport y flipped (the image upside down)");
}

// --- Lights.

Result<std::string> spotCutoff(Target& t) {
    Result<double> v = numberOf(t.p, 0.0, 180.0, "a spot cutoff must be in [0, 90], or 180");
    if (!v) return v.error();
    if (*v > 90.0 && *v != 180.0)
        return Error{"'" + t.p.key + "' = " + formatNumber(*v) +
                     " is out of range: a spot cutoff must be in [0, 90], or 180"};
    return number(&Light::spotCutoff, 0.0, 180.0, "")(t);
}

Result<std::string> positionScale(Target& t) {
    // The position's x, y, z scaled: a positional light moved along the ray from the origin
    // of its space by (factor - 1) of its distance.
    Result<double> v = numberOf(t.p, 1e-9, 1e9, "the factor must be > 0");
    if (!v) return v.error();
    const Vec4d q = t.light->position;
    t.light->position = {q.x * *v, q.y * *v, q.z * *v, q.w};
    return t.p.key.substr(0, t.p.key.rfind('.')) + ".position " +
           formatVector({q.x, q.y, q.z, q.w}) + " x " + formatNumber(*v);
}

Result<std::string> spotDirection(Target& t) {
    const auto* v = std::get_if<std::vector<double>>(&t.p.value);
    if (!v || v->size() != 3) return Error{"'" + t.p.key + "' takes [x, y, z]"};
    Vec3d& d = t.light->spotDirection;
    std::string text = t.p.key + " " + formatVector({d.x, d.y, d.z}) + " -> " + formatVector(*v);
    d = {(*v)[0], (*v)[1], (*v)[2]};
    return text;
}

// --- Objects.

Material* backMaterial(Target& t) {
    if (!t.c.lightModel.twoSide) return nullptr;
    if (!t.object->backMaterial) t.object->backMaterial = t.object->material;
    return &*t.object->backMaterial;
}

Texture* texture(Target& t) {
    return t.object->texture ? &*t.object->texture : nullptr;
}

// The texels as a driver with another GL_UNPACK_ALIGNMENT reads the client's rows (GL 2.1
// section 3.6.4): row j starts at j times its row length under that alignment; bytes past
// the client's memory read as 0.
Result<std::string> unpackAlignment(Target& t) {
    Texture* tex = texture(t);
    if (!tex) return Error{"'" + t.p.key + "' means nothing in this case"};
    Result<double> v = numberOf(t.p, 1.0, 8.0, "it must be 1, 2, 4 or 8");
    if (!v) return v.error();
    const int a = static_cast<int>(*v);
    if (*v != a || (a != 1 && a != 2 && a != 4 && a != 8))
        return Error{"'" + t.p.key + "' must be 1, 2, 4 or 8 (GL_UNPACK_ALIGNMENT)"};
    TexelImage& image = tex->image;
    if (!image.texels.empty()) {
        const std::vector<std::uint8_t> client = paddedRows(image, tex->unpackAlignment);
        const std::size_t stride = paddedRowBytes(image, a);
        const std::size_t row = static_cast<std::size_t>(image.width) * image.channels();
        for (std::size_t j = 0; j < static_cast<std::size_t>(image.height); ++j)
            for (std::size_t i = 0; i < row; ++i) {
                std::size_t at = j * stride + i;
                image.texels[j * row + i] = at < client.size() ? client[at] : 0;
            }
    }
    std::string text =
        t.p.key + " " + std::to_string(tex->unpackAlignment) + " -> " + std::to_string(a);
    tex->unpackAlignment = a;
    return text;
}

const std::vector<std::pair<std::string, TextureFilter>> kFilters = {
    {"nearest", TextureFilter::nearest}, {"linear", TextureFilter::linear}};
const std::vector<std::pair<std::string, TextureWrap>> kWraps = {
    {"repeat", TextureWrap::repeat},
    {"clamp_to_edge", TextureWrap::clampToEdge},
    {"mirrored_repeat", TextureWrap::mirroredRepeat}};

Apply materialColor(bool back, Vec4d Material::*field) {
    return color([=](Target& t) -> Vec4d* {
        Material* m = back ? backMaterial(t) : &t.object->material;
        return m ? &(m->*field) : nullptr;
    });
}

Apply shininess(bool back) {
    return [=](Target& t) -> Result<std::string> {
        Material* m = back ? backMaterial(t) : &t.object->material;
        if (!m) return Error{"'" + t.p.key + "' means nothing in this case"};
        Result<double> v = numberOf(t.p, 0.0, 4096.0,
                                    "the shininess must be in [0, 128], or up to 4096 as an "
                                    "extension");
        if (!v) return v.error();
        std::string text = t.p.key + " " + formatNumber(m->shininess) + " -> " + formatNumber(*v);
        m->shininess = *v;
        return text;
    };
}

// Every key, by its pattern ("<i>" an index into the case's lights or objects).
const std::vector<std::pair<std::string, Apply>>& registry() {
    const double inf = std::numeric_limits<double>::max();
    auto lighting = [](Target& t) { return t.c.render.lighting; };
    static const std::vector<std::pair<std::string, Apply>> keys = {
        {"depth_test", truth(ifDepthTest)},
        {"depth_func",
         choice<DepthFunc>(
             [](Target& t) { return t.c.render.depthTest ? &t.c.render.depthFunc : nullptr; },
             depthFuncNames())},
        {"front_face", choice<FrontFace>(
                           [](Target& t) {
                               return t.c.render.lighting && t.c.lightModel.twoSide
                                          ? &t.c.render.frontFace
                                          : nullptr;
                           },
                           frontFaceNames())},
        {"shade_model", choice<ShadeModel>([](Target& t) { return &t.c.render.shadeModel; },
                                           {{"flat", ShadeModel::flat},
                                            {"smooth", ShadeModel::smooth},
                                            {"phong", ShadeModel::phong}})},
        {"provoking_vertex", provokingVertex},
        {"viewport_flip_y", viewportFlipY},
        {"light_model.ambient",
         color([=](Target& t) { return lighting(t) ? &t.c.lightModel.ambient : nullptr; })},
        {"light_model.local_viewer",
         truth([=](Target& t) { return lighting(t) ? &t.c.lightModel.localViewer : nullptr; })},
        {"light_model.two_side",
         truth([=](Target& t) { return lighting(t) ? &t.c.lightModel.twoSide : nullptr; })},
        {"light_model.color_control",
         choice<ColorControl>(
             [=](Target& t) { return lighting(t) ? &t.c.lightModel.colorControl : nullptr; },
             {{"single", ColorControl::singleColor},
              {"separate_specular", ColorControl::separateSpecular}})},
        {"lights.<i>.ambient", color([](Target& t) { return &t.light->ambient; })},
        {"lights.<i>.diffuse", color([](Target& t) { return &t.light->diffuse; })},
        {"lights.<i>.specular", color([](Target& t) { return &t.light->specular; })},
        {"lights.<i>.position_scale", positionScale},
        {"lights.<i>.space",
         choice<LightSpace>([](Target& t) { return &t.light->space; },
                            {{"eye", LightSpace::eye}, {"world", LightSpace::world}})},
        {"lights.<i>.spot_direction", spotDirection},
        {"lights.<i>.spot_exponent",
         number(&Light::spotExponent, 0.0, 128.0, "the spot exponent must be in [0, 128]")},
        {"lights.<i>.spot_cutoff", spotCutoff},
        {"lights.<i>.constant_attenuation",
         number(&Light::constantAttenuation, 0.0, inf, "it must be >= 0")},
        {"lights.<i>.linear_attenuation",
         number(&Light::linearAttenuation, 0.0, inf, "it must be >= 0")},
        {"lights.<i>.quadratic_attenuation",
         number(&Light::quadraticAttenuation, 0.0, inf, "it must be >= 0")},
        {"objects.<i>.material.ambient", materialColor(false, &Material::ambient)},
        {"objects.<i>.material.diffuse", materialColor(false, &Material::diffuse)},
        {"objects.<i>.material.specular", materialColor(false, &Material::specular)},
        {"objects.<i>.material.emission", materialColor(false, &Material::emission)},
        {"objects.<i>.material.shininess", shininess(false)},
        {"objects.<i>.back_material.ambient", materialColor(true, &Material::ambient)},
        {"objects.<i>.back_material.diffuse", materialColor(true, &Material::diffuse)},
        {"objects.<i>.back_material.specular", materialColor(true, &Material::specular)},
        {"objects.<i>.back_material.emission", materialColor(true, &Material::emission)},
        {"objects.<i>.back_material.shininess", shininess(true)},
        {"objects.<i>.texture.min_filter",
         choice<TextureFilter>(
             [](Target& t) { return texture(t) ? &texture(t)->minFilter : nullptr; }, kFilters)},
        {"objects.<i>.texture.mag_filter",
         choice<TextureFilter>(
             [](Target& t) { return texture(t) ? &texture(t)->magFilter : nullptr; }, kFilters)},
        {"objects.<i>.texture.wrap_s",
         choice<TextureWrap>([](Target& t) { return texture(t) ? &texture(t)->wrapS : nullptr; },
                             kWraps)},
        {"objects.<i>.texture.wrap_t",
         choice<TextureWrap>([](Target& t) { return texture(t) ? &texture(t)->wrapT : nullptr; },
                             kWraps)},
        {"objects.<i>.texture.env_mode",
         choice<TextureEnvMode>(
             [](Target& t) { return texture(t) ? &texture(t)->envMode : nullptr; },
             {{"modulate", TextureEnvMode::modulate}, {"replace", TextureEnvMode::replace}})},
        {"objects.<i>.texture.unpack_alignment", unpackAlignment},
    };
    return keys;
}

}  // namespace

std::vector<std::string> perturbableKeys() {
    std::vector<std::string> keys;
    for (const auto& [pattern, apply] : registry()) keys.push_back(pattern);
    return keys;
}

std::string keyPattern(const std::string& key) {
    // An index into the lights or objects becomes "<i>".
    std::vector<std::string> parts = splitKey(key);
    if (parts.size() < 3 || (parts[0] != "lights" && parts[0] != "objects")) return key;
    return parts[0] + ".<i>" + key.substr(parts[0].size() + 1 + parts[1].size());
}

Result<std::string> applyPerturbation(const Perturbation& p, Case& c, PrecisionProfile& precision) {
    std::vector<std::string> parts = splitKey(p.key);
    Target t{p, c, precision};
    const std::string pattern = keyPattern(p.key);
    if (pattern != p.key) {
        bool lights = parts[0] == "lights";
        Result<std::size_t> i =
            indexOf(parts[1], lights ? c.lights.size() : c.objects.size(), parts[0]);
        if (!i) return i.error();
        if (lights)
            t.light = &c.lights[*i];
        else
            t.object = &c.objects[*i];
    }
    for (const auto& [key, apply] : registry()) {
        if (key != pattern) continue;
        Result<std::string> text = apply(t);
        const Light* l = t.light;
        if (text && l && l->position.w != 0.0 && l->constantAttenuation == 0.0 &&
            l->linearAttenuation == 0.0 && l->quadraticAttenuation == 0.0)
            return Error{"'" + p.key +
                         "' leaves every attenuation coefficient of a positional light at 0"};
        return text;
    }
    return Error{"unknown perturbation key '" + p.key + "'"};
}

Case perturbedReference(const Case& c) {
    Case r = c;
    PrecisionProfile ignored;
    for (const Perturbation& p : c.perturbations) (void)applyPerturbation(p, r, ignored);
    r.perturbations.clear();
    return r;
}

PrecisionProfile perturbedPrecision(const Case& c, const PrecisionProfile& precision) {
    Case scratch = c;
    PrecisionProfile r = precision;
    for (const Perturbation& p : c.perturbations) (void)applyPerturbation(p, scratch, r);
    return r;
}

std::string perturbationDescription(const Case& c) {
    Case scratch = c;
    PrecisionProfile profile;
    std::string text;
    for (const Perturbation& p : c.perturbations) {
        Result<std::string> t = applyPerturbation(p, scratch, profile);
        if (t) text += (text.empty() ? "" : "; ") + *t;
    }
    return text;
}

bool flipsViewport(const Case& c) {
    for (const Perturbation& p : c.perturbations)
        if (p.key == "viewport_flip_y" && std::get_if<bool>(&p.value) && std::get<bool>(p.value))
            return true;
    return false;
}

}  // namespace shadecheck
