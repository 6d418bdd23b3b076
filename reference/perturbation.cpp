#include "perturbation.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "raster.h"

namespace shadecheck {

namespace {

std::string formatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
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

Result<double> numberOf(const Perturbation& p, double lo, double hi, const std::string& range) {
    const double* v = std::get_if<double>(&p.value);
    if (!v) return Error{"'" + p.key + "' takes a number"};
    if (!std::isfinite(*v) || *v < lo || *v > hi)
        return Error{"'" + p.key + "' = " + formatNumber(*v) + " is out of range: " + range};
    return *v;
}

Result<std::string> nameOf(const Perturbation& p, const std::string& a, const std::string& b) {
    const std::string* v = std::get_if<std::string>(&p.value);
    if (!v || (*v != a && *v != b))
        return Error{"'" + p.key + "' takes \"" + a + "\" or \"" + b + "\""};
    return *v;
}

// Sets a number and describes the change.
Result<std::string> setNumber(const Perturbation& p, double& target, double lo, double hi,
                              const std::string& range) {
    Result<double> v = numberOf(p, lo, hi, range);
    if (!v) return v.error();
    std::string text = p.key + " " + formatNumber(target) + " -> " + formatNumber(*v);
    target = *v;
    return text;
}

const char* filterName(TextureFilter f) {
    return f == TextureFilter::nearest ? "nearest" : "linear";
}

Result<std::string> perturbLight(const Perturbation& p, const std::vector<std::string>& parts,
                                 Case& c) {
    if (parts.size() != 3) return Error{"unknown perturbation key '" + p.key + "'"};
    Result<std::size_t> i = indexOf(parts[1], c.lights.size(), "lights");
    if (!i) return i.error();
    Light& l = c.lights[*i];
    const std::string& k = parts[2];
    const double inf = std::numeric_limits<double>::max();
    Result<std::string> text = Error{"unknown light key '" + p.key + "'"};
    if (k == "spot_cutoff") {
        Result<double> v = numberOf(p, 0.0, 180.0, "a spot cutoff must be in [0, 90], or 180");
        if (!v) return v.error();
        if (*v > 90.0 && *v != 180.0)
            return Error{"'" + p.key + "' = " + formatNumber(*v) +
                         " is out of range: a spot cutoff must be in [0, 90], or 180"};
        text = setNumber(p, l.spotCutoff, 0.0, 180.0, "");
    } else if (k == "spot_exponent") {
        text = setNumber(p, l.spotExponent, 0.0, 128.0, "the spot exponent must be in [0, 128]");
    } else if (k == "constant_attenuation") {
        text = setNumber(p, l.constantAttenuation, 0.0, inf, "it must be >= 0");
    } else if (k == "linear_attenuation") {
        text = setNumber(p, l.linearAttenuation, 0.0, inf, "it must be >= 0");
    } else if (k == "quadratic_attenuation") {
        text = setNumber(p, l.quadraticAttenuation, 0.0, inf, "it must be >= 0");
    } else if (k == "position_scale") {
        // The position's x, y, z scaled: a positional light moved along the ray from the
        // origin of its space by (factor - 1) of its distance.
        Result<double> v = numberOf(p, 1e-9, 1e9, "the factor must be > 0");
        if (!v) return v.error();
        const Vec4d& q = l.position;
        text = "lights." + parts[1] + ".position (" + formatNumber(q.x) + ", " + formatNumber(q.y) +
               ", " + formatNumber(q.z) + ", " + formatNumber(q.w) + ") x " + formatNumber(*v);
        l.position = {q.x * *v, q.y * *v, q.z * *v, q.w};
    }
    if (text && l.position.w != 0.0 && l.constantAttenuation == 0.0 && l.linearAttenuation == 0.0 &&
        l.quadraticAttenuation == 0.0)
        return Error{"'" + p.key +
                     "' leaves every attenuation coefficient of a positional light at 0"};
    return text;
}

Result<std::string> perturbObject(const Perturbation& p, const std::vector<std::string>& parts,
                                  Case& c) {
    if (parts.size() != 4) return Error{"unknown perturbation key '" + p.key + "'"};
    Result<std::size_t> i = indexOf(parts[1], c.objects.size(), "objects");
    if (!i) return i.error();
    Object& o = c.objects[*i];
    if (parts[2] == "material" && parts[3] == "shininess")
        return setNumber(p, o.material.shininess, 0.0, 4096.0,
                         "the shininess must be in [0, 128], or up to 4096 as an extension");
    if (parts[2] == "texture" && (parts[3] == "min_filter" || parts[3] == "mag_filter")) {
        if (!o.texture) return Error{"'" + p.key + "': objects." + parts[1] + " has no texture"};
        Result<std::string> name = nameOf(p, "nearest", "linear");
        if (!name) return name.error();
        TextureFilter& f = parts[3] == "min_filter" ? o.texture->minFilter : o.texture->magFilter;
        std::string text = p.key + " " + filterName(f) + " -> " + *name;
        f = *name == "nearest" ? TextureFilter::nearest : TextureFilter::linear;
        return text;
    }
    return Error{"unknown object key '" + p.key + "'"};
}

}  // namespace

Result<std::string> applyPerturbation(const Perturbation& p, Case& c, PrecisionProfile& precision) {
    std::vector<std::string> parts = splitKey(p.key);
    if (parts[0] == "lights") return perturbLight(p, parts, c);
    if (parts[0] == "objects") return perturbObject(p, parts, c);
    if (p.key == "provoking_vertex") {
        // GL's provoking vertex is the last (GL 2.1 section 2.14.7): the reference shades a
        // flat triangle with the other one, as a driver with the wrong convention would.
        Result<std::string> name = nameOf(p, "first", "last");
        if (!name) return name.error();
        using PV = PrecisionProfile::ProvokingVertex;
        std::string text = std::string("provoking_vertex ") +
                           (precision.provokingVertex == PV::last ? "last" : "first") + " -> " +
                           *name;
        precision.provokingVertex = *name == "first" ? PV::first : PV::last;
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

BandImage renderPerturbedReference(const Case& c, const SceneGeometry& geometry,
                                   const PrecisionProfile& precision) {
    if (c.perturbations.empty()) return renderReference(c, geometry, precision);
    return renderReference(perturbedReference(c), geometry, perturbedPrecision(c, precision));
}

}  // namespace shadecheck
