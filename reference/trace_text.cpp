#include "trace_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <variant>

namespace shadecheck {

namespace {

// Locale-independent fixed notation.
std::string fixed(double v, int decimals) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    if (ec != std::errc()) return "?";
    std::string s(buf, end);
    return s == "-0" || s.find_first_not_of("-0.") == std::string::npos ? s.substr(s[0] == '-') : s;
}
// Six significant digits, for geometry and factors.
std::string num(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
    if (ec != std::errc()) return "?";
    return std::string(buf, end);
}
std::string vec(const Vec3d& v) {
    return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")";
}
std::string interval(const Interval& v) {
    if (!v.bounded()) return "[any]";
    return "[" + num(v.lo) + ", " + num(v.hi) + "]";
}
std::string scalar(double nominal, const Interval& band) {
    return num(nominal) + " " + interval(band);
}
// A color channel in 8-bit units: nominal [lo, hi].
std::string lsb(double v) {
    return fixed(255.0 * v, 2);
}
std::string channel(double nominal, double lo, double hi) {
    return lsb(nominal) + " [" + lsb(lo) + ", " + lsb(hi) + "]";
}
std::string channel(double nominal, const Interval& band) {
    if (!band.bounded()) return lsb(nominal) + " [any]";
    return channel(nominal, band.lo, band.hi);
}
constexpr const char* kChannels[] = {"R", "G", "B", "A"};

std::string rgb(const Vec3d& n, const Vec3<Interval>& b) {
    return "R " + channel(n.x, b.x) + "  G " + channel(n.y, b.y) + "  B " + channel(n.z, b.z);
}
std::string rgba(const Rgba& n, const Rgba& lo, const Rgba& hi, int count = 4) {
    std::string s;
    for (int ch = 0; ch < count; ++ch)
        s += std::string(ch ? "  " : "") + kChannels[ch] + " " + channel(n[ch], lo[ch], hi[ch]);
    return s;
}
std::string rgba(const Rgba& n, const Color<Interval>& band, int count = 4) {
    Rgba lo{}, hi{};
    for (int ch = 0; ch < 4; ++ch) lo[ch] = band[ch].lo, hi[ch] = band[ch].hi;
    return rgba(n, lo, hi, count);
}
// `count` channels of a shade from channel `first`.
std::string shade(const Shade& v, int first, int count = 4) {
    Rgba n{}, lo{}, hi{};
    for (int ch = 0; ch < count; ++ch)
        n[ch] = v[first + ch].value, lo[ch] = v[first + ch].band.lo, hi[ch] = v[first + ch].band.hi;
    return rgba(n, lo, hi, count);
}

const char* shapeName(const Shape& s) {
    if (std::holds_alternative<Torus>(s)) return "torus";
    if (std::holds_alternative<Sphere>(s)) return "sphere";
    if (std::holds_alternative<Quad>(s)) return "quad";
    return "plane";
}
const char* filterName(TextureFilter f) {
    return f == TextureFilter::nearest ? "NEAREST" : "LINEAR";
}
const char* shadeModelName(ShadeModel m) {
    return m == ShadeModel::flat ? "flat" : m == ShadeModel::smooth ? "smooth (Gouraud)" : "phong";
}

// The lighting equation's sum (2.14.1), term by term, at one vertex or fragment.
void lightingLines(std::string& out, const std::string& indent, const LightingTrace<double>& n,
                   const LightingTrace<Interval>& b, const Case& c) {
    out += indent + "emission e_cm                    " + rgb(n.emission, b.emission) + "\n";
    out +=
        indent + "global ambient a_cm * a_cs       " + rgb(n.globalAmbient, b.globalAmbient) + "\n";
    for (std::size_t i = 0; i < n.lights.size() && i < b.lights.size(); ++i) {
        const LightTerms<double>& t = n.lights[i];
        const LightTerms<Interval>& tb = b.lights[i];
        const Light& l = c.lights[i];
        out += indent + "light " + std::to_string(i) +
               (l.position.w == 0 ? " (directional)" : " (positional)") +
               ": n . VP = " + scalar(t.nDotL, tb.nDotL) +
               ", attenuation att (2.4) = " + scalar(t.attenuation, tb.attenuation) +
               ", spot (2.5) = " + scalar(t.spot, tb.spot) +
               (l.spotCutoff == 180.0 ? " (no cone)"
                                      : " (cutoff " + num(l.spotCutoff) + " degrees, exponent " +
                                            num(l.spotExponent) + ")") +
               "\n";
        out += indent + "  ambient a_cm * a_cl            " + rgb(t.ambient, tb.ambient) + "\n";
        out += indent + "  diffuse (n . VP) d_cm * d_cl   " + rgb(t.diffuse, tb.diffuse) + "\n";
        out += indent + "  specular f (n . h)^s s_cm s_cl " + rgb(t.specular, tb.specular) +
               "  (n . h = " + scalar(t.specularCosine, tb.specularCosine) + ")\n";
        out += indent + "  times att * spot = " + scalar(t.scale, tb.scale) + "\n";
    }
}

bool sameClip(const Vec4d& a, const Vec4d& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}

void rasterLines(std::string& out, const FragmentExplanation& e, const PixelTrace& trace) {
    const TracedFragment& f = e.raster;
    const char* names[] = {"a", "b", "c"};
    out += "  Rasterization (3.5.1): the triangle in window coordinates (x, y, z; 1/w_clip):\n";
    for (std::size_t k = 0; k < 3; ++k) {
        out += "    " + std::string(names[k]) + " = (" + num(f.window[k].x) + ", " +
               num(f.window[k].y) + ", " + num(f.window[k].z) + "; " + num(f.window[k].w) + ")";
        std::string which = " (a vertex made by clipping, 2.12)";
        for (const VertexTrace& v : e.vertices)
            if (sameClip(f.vertices[k].clip, v.clip))
                which = " = vertex " + std::to_string(v.index);
        out += which + "\n";
    }
    out += "    distance of the center from edges bc, ca, ab: " + num(f.edgeDistance[0]) + ", " +
           num(f.edgeDistance[1]) + ", " + num(f.edgeDistance[2]) +
           " px (negative: outside; within " + num(trace.raster.edgeTolerance) +
           " px an implementation may decide either way)\n";
    out +=
        std::string("    covers the center: ") +
        (f.coversByRule ? "yes, by the reference's tie rule" : "no, by the reference's tie rule") +
        "; " +
        (f.surelyCovers ? "surely (every conformant snapping covers it)"
         : f.ambiguous  ? "maybe (an edge is within the snapping tolerance)"
                        : "not surely") +
        "\n";
    out += "    barycentric (a, b, c) = (" + num(f.barycentric[0]) + ", " + num(f.barycentric[1]) +
           ", " + num(f.barycentric[2]) + "); perspective-correct weights (equation 3.8) = (" +
           num(f.f.weights[0]) + ", " + num(f.f.weights[1]) + ", " + num(f.f.weights[2]) + ")\n";
    out +=
        "    depth z = z_a + b (z_b - z_a) + c (z_c - z_a) = " + num(f.depth) +
        (trace.reference.render.depthTest
             ? std::string(" (depth test ") + nameOf(trace.reference.render.depthFunc) + ", 4.1.6)"
             : std::string(" (depth test off)")) +
        "\n";
    std::string visibility =
        f.nominal ? "it wrote the nominal value" : "it did not write the nominal value";
    visibility +=
        f.visible ? "; it may be the visible fragment: its band joins the pixel's"
                  : "; hidden: a fragment that surely covers the pixel wins (nearer with the depth "
                    "test, drawn later without it)";
    out += "    " + visibility + "\n";
}

void vertexLines(std::string& out, const FragmentExplanation& e, const PixelTrace& trace) {
    const Case& c = trace.reference;
    const bool flat = c.render.shadeModel == ShadeModel::flat;
    if (!c.render.lighting) {
        out += "  Vertex colors (lighting off: the current color, 2.14):\n";
    } else if (c.render.shadeModel == ShadeModel::phong) {
        return;  // lit per fragment below
    } else {
        out += std::string("  Vertex lighting (2.14.1), ") + (e.raster.front ? "front" : "back") +
               " material" + (e.raster.front ? "" : ", normal reversed (two-sided)") +
               "; colors in 8-bit units, nominal [band]:\n";
    }
    for (std::size_t k = 0; k < 3; ++k) {
        const VertexTrace& v = e.vertices[k];
        out +=
            "    vertex " + std::to_string(v.index) +
            (flat && k == e.provoking ? " (provoking, 2.14.7: its color is the triangle's)" : "") +
            ": eye position " + vec(v.eye.p) + ", normal " + vec(v.eye.n) + "\n";
        if (v.lit) lightingLines(out, "      ", v.terms, v.termsBand, c);
        out += std::string(v.lit ? "      c_pri (clamped, 2.14.6)        "
                                 : "      color                          ") +
               shade(v.shade, 0) + "\n";
        if (c.lightModel.colorControl == ColorControl::separateSpecular)
            out += "      c_sec (separate specular)      " + shade(v.shade, 4, 3) + "\n";
    }
}

void textureLines(std::string& out, const std::string& what, const TextureTrace& t,
                  const Texture& tex) {
    const double lambda = t.rho > 0 ? std::log2(t.rho) : -INFINITY;
    out += "  " + what + " (3.8): (s, t) = (" + num(t.s) + ", " + num(t.t) + "), give or take (" +
           num(t.sError) + ", " + num(t.tError) + "); rho = " + num(t.rho) +
           " texels per pixel, lambda = log2 rho = " + num(lambda) + " -> " +
           (t.rho > 1.0 ? "minified" : "magnified") + ", " + filterName(t.taps.filter) +
           " (3.8.8, 3.8.9); " + std::to_string(tex.image.width) + "x" +
           std::to_string(tex.image.height) + "\n";
    out += "    (u, v) = (" + num(t.taps.u) + ", " + num(t.taps.v) + ")";
    if (t.taps.filter == TextureFilter::linear)
        out += ", alpha = frac(u - 1/2) = " + num(t.taps.alpha) +
               ", beta = frac(v - 1/2) = " + num(t.taps.beta) + " (equation 3.26)";
    out += "\n";
    for (const TexelTap& tap : t.taps.taps()) {
        out += "    texel (" + std::to_string(tap.i) + ", " + std::to_string(tap.j) + ") weight " +
               num(tap.weight) + ": ";
        for (int ch = 0; ch < 4; ++ch)
            out += std::string(ch ? "  " : "") + kChannels[ch] + " " + lsb(tap.texel[ch]);
        out += "\n";
    }
    out += "    sample                           " + rgba(t.value, t.band.lo, t.band.hi) +
           (t.band.ambiguous ? "  (other texels possible: cause texture)" : "") + "\n";
}

void fragmentLines(std::string& out, const FragmentExplanation& e, const PixelTrace& trace) {
    const Case& c = trace.reference;
    const FragmentTrace& s = e.stages;
    const Object& o = c.objects[e.raster.objectIndex];
    if (s.phong) {
        out += std::string("  Phong shading (per fragment, 2.14.1 at the pixel), ") +
               (e.raster.front ? "front" : "back") + " material:\n";
        out += "    eye position " + vec(e.raster.f.pEye) + " " + interval(s.band.position.x) +
               " " + interval(s.band.position.y) + " " + interval(s.band.position.z) + "\n";
        out += "    interpolated normal " + vec(e.raster.f.nEye) + ", shading normal " +
               vec(s.nominal.normal) + " " + interval(s.band.normal.x) + " " +
               interval(s.band.normal.y) + " " + interval(s.band.normal.z) + "\n";
        if (s.normalMap && o.normalMap) {
            textureLines(out, "Normal map (n = 2c - 1 in the tangent frame)", *s.normalMap,
                         *o.normalMap);
        }
        lightingLines(out, "    ", s.nominal.lighting, s.band.lighting, c);
    } else {
        out += std::string("  Interpolated color (") + shadeModelName(c.render.shadeModel) +
               ", equation 3.8; the band widened by the color's screen gradient times the " +
               "snapping distance):\n";
    }
    out += "    primary                          " + rgba(s.nominal.primary, s.band.primary) + "\n";
    if (c.lightModel.colorControl == ColorControl::separateSpecular)
        out += "    secondary                        " +
               rgba(s.nominal.secondary, s.band.secondary, 3) + "\n";
    if (s.texture && o.texture) {
        textureLines(out, "Texture", *s.texture, *o.texture);
        const bool modulate = o.texture->envMode == TextureEnvMode::modulate;
        out += std::string("  Texture environment (3.8.13, table 3.21): ") +
               (modulate ? "MODULATE, C = Cf Ct" : "REPLACE, C = Ct") +
               (o.texture->format == TexelFormat::rgba ? (modulate ? ", A = Af At" : ", A = At")
                                                       : ", A = Af (RGB texture)") +
               "\n    primary                          " +
               rgba(s.nominal.textured, s.band.textured) + "\n";
    }
    out +=
        "  Color sum (3.9): primary + secondary, clamped\n    color                            " +
        rgba(s.nominal.sum, s.band.sum) + "\n";
}

}  // namespace

DriverSample driverSampleOf(const WorstPixel& worst, const std::string& source) {
    DriverSample d;
    d.source = source;
    d.rendered = true;
    d.rgba = worst.driver;
    d.errorLsb = worst.errorLsb;
    for (int ch = 0; ch < 4; ++ch)
        d.excessLsb =
            std::max(d.excessLsb, lsbBeyondBand(worst.driver[ch], worst.lo[ch], worst.hi[ch]));
    d.outside = d.excessLsb >= 1.f;
    d.cause = d.outside ? worst.cause : Cause::none;
    return d;
}

std::string traceText(const PixelTrace& trace, const DriverSample* driver) {
    const Case& c = trace.reference;
    std::string out;
    const int glY = trace.height - 1 - trace.y;
    out += "Pixel (" + std::to_string(trace.x) + ", " + std::to_string(trace.y) + ") of " + c.id +
           " (" + std::to_string(trace.width) + "x" + std::to_string(trace.height) +
           ", row 0 at the top as the report shows it) is GL window pixel (" +
           std::to_string(trace.x) + ", " + std::to_string(glY) + "), sampled at its center (" +
           num(trace.x + 0.5) + ", " + num(glY + 0.5) + ") (3.5.1).\n";
    const PrecisionProfile& p = trace.precision;
    const std::string reasons = precisionReason(p);
    out += "Precision profile: subpixel bits " + std::to_string(p.subpixelBits) +
           ", subtexel bits " + std::to_string(p.subtexelBits) + ", filtered value bits " +
           std::to_string(p.filteredValueBits) + ", color bits " + std::to_string(p.colorBits) +
           ", relative error " + num(p.relativeError) + " (2.1.1), provoking vertex " +
           (p.provokingVertex == PrecisionProfile::ProvokingVertex::last ? "last" : "first") +
           (reasons.empty() ? "" : " (" + reasons + ")") + ".\n";
    if (!trace.perturbation.empty())
        out += "Negative case: the reference is drawn with " + trace.perturbation + ".\n";
    out += "A vertex may move " + num(trace.raster.positionError) +
           " px (snapping and float error); colors are in 8-bit units (255 x value) as nominal "
           "[band lo, band hi].\n";

    std::size_t count = trace.fragments.size();
    out += "\n" + std::to_string(count) + (count == 1 ? " triangle may" : " triangles may") +
           " cover the pixel.\n";
    for (std::size_t i = 0; i < count; ++i) {
        const FragmentExplanation& e = trace.fragments[i];
        const Object& o = c.objects[e.raster.objectIndex];
        out += "\nFragment " + std::to_string(i + 1) + ": primitive " +
               std::to_string(e.raster.sequence) + " (object " +
               std::to_string(e.raster.objectIndex) + ", " + shapeName(o.shape) + ", vertices " +
               std::to_string(e.vertices[0].index) + ".." + std::to_string(e.vertices[2].index) +
               "), " + (e.raster.front ? "front" : "back") + "-facing (2.6)\n";
        rasterLines(out, e, trace);
        vertexLines(out, e, trace);
        fragmentLines(out, e, trace);
        if (e.raster.visible)
            out += "  band of this fragment             " +
                   rgba(e.stages.nominal.sum, e.raster.band.lo, e.raster.band.hi) + "\n";
    }

    const RasterTrace& r = trace.raster;
    Rgba n, lo, hi;
    for (int ch = 0; ch < 4; ++ch) n[ch] = r.nominal[ch], lo[ch] = r.lo[ch], hi[ch] = r.hi[ch];
    out += "\nThe pixel: the nominal value of the visible fragment";
    out += count == 0 ? " (none: the background, glClearColor)" : "";
    out += "; the band, the union over every fragment that may be visible";
    out += r.backgroundJoins ? " and the background (nothing surely covers it)" : "";
    out += "\n  pixel                            " + rgba(n, lo, hi) + "\n";
    out += std::string("  widened most by: ") + causeName(r.widest) +
           (r.coverageAmbiguous ? " (coverage-ambiguous)" : "") + "\n";
    if (!driver) return out;
    out += "\nDriver " + driver->source + ": ";
    if (!driver->rendered) return out + "no image: " + driver->problem + "\n";
    for (int ch = 0; ch < 4; ++ch)
        out += std::string(ch ? "  " : "") + kChannels[ch] + " " + std::to_string(driver->rgba[ch]);
    out += "\n  ";
    if (driver->outside)
        out += "OUTSIDE the band by " + fixed(driver->excessLsb, 2) + " LSB (cause " +
               causeName(driver->cause) + ")";
    else
        out += "inside the band (a value less than 1 LSB beyond it passes)";
    out += "; " + fixed(driver->errorLsb, 2) + " LSB from the nominal value\n";
    return out;
}

}  // namespace shadecheck
