#include "stress_toml.h"

#include <charconv>
#include <initializer_list>
#include <sstream>

namespace shadecheck {

namespace {

// The shortest decimal that reads back as exactly v ("0.015625", "1e-05", "3").
std::string number(double v) {
    char text[32];
    auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    return ec == std::errc() ? std::string(text, end) : "nan";
}

std::string numbers(std::initializer_list<double> vs) {
    std::string s = "[";
    for (double v : vs) s += (s.size() > 1 ? ", " : "") + number(v);
    return s + "]";
}

std::string quoted(const std::string& s) {
    std::string q = "\"";
    for (char ch : s) {
        if (ch == '"' || ch == '\\') q += '\\';
        q += ch;
    }
    return q + "\"";
}

std::string vec(const Vec2d& v) {
    return numbers({v.x, v.y});
}
std::string vec(const Vec3d& v) {
    return numbers({v.x, v.y, v.z});
}
std::string vec(const Vec4d& v) {
    return numbers({v.x, v.y, v.z, v.w});
}
std::string truth(bool b) {
    return b ? "true" : "false";
}

const char* nameOf(ShadeModel m) {
    return m == ShadeModel::flat ? "flat" : m == ShadeModel::phong ? "phong" : "smooth";
}
const char* nameOf(TextureFilter f) {
    return f == TextureFilter::nearest ? "nearest" : "linear";
}
const char* nameOf(TextureWrap w) {
    return w == TextureWrap::repeat        ? "repeat"
           : w == TextureWrap::clampToEdge ? "clamp_to_edge"
                                           : "mirrored_repeat";
}

class Writer {
  public:
    void table(const std::string& name) { out_ << "\n[" << name << "]\n"; }
    void arrayTable(const std::string& name) { out_ << "\n[[" << name << "]]\n"; }
    void key(const std::string& k, const std::string& value) {
        out_ << k << " = " << value << "\n";
    }
    void key(const std::string& k, double v) { key(k, number(v)); }
    void key(const std::string& k, int v) { key(k, std::to_string(v)); }
    std::string text() const { return out_.str(); }

  private:
    std::ostringstream out_;
};

void writeMaterial(Writer& w, const std::string& name, const Material& m) {
    w.table(name);
    w.key("ambient", vec(m.ambient));
    w.key("diffuse", vec(m.diffuse));
    w.key("specular", vec(m.specular));
    w.key("emission", vec(m.emission));
    w.key("shininess", m.shininess);
}

void writeTexture(Writer& w, const std::string& name, const Texture& t, bool isNormalMap) {
    w.table(name);
    if (const auto* ch = std::get_if<CheckerImage>(&t.source)) {
        w.key("source", quoted("checker"));
        w.key("squares", numbers({double(ch->squaresX), double(ch->squaresY)}));
        w.key("color0", vec(ch->color0));
        w.key("color1", vec(ch->color1));
    } else if (const auto* g = std::get_if<GradientImage>(&t.source)) {
        w.key("source", quoted("gradient"));
        w.key("bottom_left", vec(g->bottomLeft));
        w.key("bottom_right", vec(g->bottomRight));
        w.key("top_left", vec(g->topLeft));
        w.key("top_right", vec(g->topRight));
    } else {
        w.key("source", quoted("file"));
        w.key("path", quoted(std::get<FileImage>(t.source).path));
    }
    if (!std::holds_alternative<FileImage>(t.source)) {
        w.key("width", t.width);
        w.key("height", t.height);
    }
    w.key("format", quoted(t.format == TexelFormat::rgb ? "rgb" : "rgba"));
    w.key("unpack_alignment", t.unpackAlignment);
    w.key("min_filter", quoted(nameOf(t.minFilter)));
    w.key("mag_filter", quoted(nameOf(t.magFilter)));
    w.key("wrap_s", quoted(nameOf(t.wrapS)));
    w.key("wrap_t", quoted(nameOf(t.wrapT)));
    if (!isNormalMap)
        w.key("env_mode", quoted(t.envMode == TextureEnvMode::replace ? "replace" : "modulate"));
}

void writeShape(Writer& w, const Shape& shape) {
    if (const auto* t = std::get_if<Torus>(&shape)) {
        w.key("shape", quoted("torus"));
        w.key("R1", t->R1);
        w.key("R2", t->R2);
        w.key("N1", t->N1);
        w.key("N2", t->N2);
    } else if (const auto* s = std::get_if<Sphere>(&shape)) {
        w.key("shape", quoted("sphere"));
        w.key("radius", s->radius);
        w.key("slices", s->slices);
        w.key("stacks", s->stacks);
    } else if (const auto* q = std::get_if<Quad>(&shape)) {
        w.key("shape", quoted("quad"));
        w.key("size", vec(q->size));
        w.key("diagonal",
              quoted(q->diagonal == Diagonal::bottomLeftToTopRight ? "bl-tr" : "tl-br"));
    } else {
        const auto& p = std::get<PlaneGrid>(shape);
        w.key("shape", quoted("plane"));
        w.key("size", vec(p.size));
        w.key("cells", numbers({double(p.cellsX), double(p.cellsY)}));
    }
}

void writeObject(Writer& w, const Case& c, const Object& o) {
    w.arrayTable("objects");
    writeShape(w, o.shape);
    const Transform& t = o.transform;
    w.key("translate", vec(t.translate));
    w.key("rotate", numbers({t.rotateDegrees, t.rotateAxis.x, t.rotateAxis.y, t.rotateAxis.z}));
    w.key("scale", vec(t.scale));
    w.key("texcoord_scale", vec(o.texcoordScale));
    w.key("texcoord_offset", vec(o.texcoordOffset));
    if (!c.render.lighting) w.key("color", vec(o.color));
    if (c.render.lighting) writeMaterial(w, "objects.material", o.material);
    if (c.render.lighting && c.lightModel.twoSide && o.backMaterial)
        writeMaterial(w, "objects.back_material", *o.backMaterial);
    if (o.texture) writeTexture(w, "objects.texture", *o.texture, false);
    if (o.normalMap && c.render.lighting && c.render.shadeModel == ShadeModel::phong)
        writeTexture(w, "objects.normal_map", *o.normalMap, true);
}

void writeLight(Writer& w, const Light& l) {
    w.arrayTable("lights");
    w.key("space", quoted(l.space == LightSpace::world ? "world" : "eye"));
    w.key("position", vec(l.position));
    w.key("ambient", vec(l.ambient));
    w.key("diffuse", vec(l.diffuse));
    w.key("specular", vec(l.specular));
    w.key("spot_direction", vec(l.spotDirection));
    w.key("spot_exponent", l.spotExponent);
    w.key("spot_cutoff", l.spotCutoff);
    w.key("constant_attenuation", l.constantAttenuation);
    w.key("linear_attenuation", l.linearAttenuation);
    w.key("quadratic_attenuation", l.quadraticAttenuation);
}

void writeCamera(Writer& w, const Camera& cam) {
    w.table("camera");
    if (const auto* p = std::get_if<Perspective>(&cam.projection)) {
        w.key("projection", quoted("perspective"));
        w.key("fovy", p->fovyDegrees);
        w.key("near", p->near);
        w.key("far", p->far);
    } else {
        const auto& o = std::get<Orthographic>(cam.projection);
        w.key("projection", quoted("ortho"));
        w.key("left", o.left);
        w.key("right", o.right);
        w.key("bottom", o.bottom);
        w.key("top", o.top);
        w.key("near", o.near);
        w.key("far", o.far);
    }
    w.key("eye", vec(cam.eye));
    w.key("center", vec(cam.center));
    w.key("up", vec(cam.up));
}

void writeRender(Writer& w, const Case& c) {
    const RenderState& r = c.render;
    w.table("render");
    w.key("lighting", truth(r.lighting));
    w.key("depth_test", truth(r.depthTest));
    if (r.depthTest) w.key("depth_func", quoted(nameOf(r.depthFunc)));
    if (r.lighting && c.lightModel.twoSide) w.key("front_face", quoted(nameOf(r.frontFace)));
    w.key("shade_model", quoted(nameOf(r.shadeModel)));
    w.key("texcoord_interpolation",
          quoted(r.texcoordInterpolation == TexcoordInterpolation::affine ? "affine"
                                                                          : "perspective"));
    if (!r.lighting) return;
    w.key("specular_model",
          quoted(r.specularModel == SpecularModel::phong ? "phong" : "blinn-phong"));
    w.key("diffuse_falloff",
          quoted(r.diffuseFalloff == DiffuseFalloff::inverseDistance ? "inverse-distance"
                                                                     : "attenuation"));
    w.key("spot_factor", quoted(r.spotFactor == SpotFactor::lecture ? "lecture" : "exponent"));
}

}  // namespace

std::string caseToml(const Case& c) {
    Writer w;
    w.key("summary", quoted(c.summary));
    w.table("image");
    w.key("width", c.width);
    w.key("height", c.height);
    w.key("background", vec(c.background));
    writeCamera(w, c.camera);
    writeRender(w, c);
    if (c.render.lighting) {
        w.table("light_model");
        w.key("ambient", vec(c.lightModel.ambient));
        w.key("local_viewer", truth(c.lightModel.localViewer));
        w.key("two_side", truth(c.lightModel.twoSide));
        w.key("color_control", quoted(c.lightModel.colorControl == ColorControl::separateSpecular
                                          ? "separate_specular"
                                          : "single"));
        for (const Light& l : c.lights) writeLight(w, l);
    }
    for (const Object& o : c.objects) writeObject(w, c, o);
    return w.text();
}

}  // namespace shadecheck
