#include "case_parser.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "perturbation.h"
#include "toml_reader.h"

namespace shadecheck {

namespace {

void readMaterial(TableReader& parent, const std::string& key, const toml::table& t, Material& m) {
    TableReader r(t, parent.where(key), parent.errors(), parent.path());
    r.color("ambient", m.ambient);
    r.color("diffuse", m.diffuse);
    r.color("specular", m.specular);
    r.color("emission", m.emission);
    // GL rejects a shininess outside [0, 128] (GL 2.1 table 2.10); the reference goes on to
    // 4096 as an extension, which shaders can express and fixed function cannot.
    r.number("shininess", m.shininess, 0.0, 4096.0,
             "the shininess must be in [0, 128], or up to 4096 as an extension");
    r.finish();
}

void readLight(TableReader& r, Light& l) {
    r.choice<LightSpace>("space", l.space,
                         {{"eye", LightSpace::eye}, {"world", LightSpace::world}});
    r.vec4("position", l.position);
    r.color("ambient", l.ambient);
    r.color("diffuse", l.diffuse);
    r.color("specular", l.specular);
    r.vec3("spot_direction", l.spotDirection);
    r.number("spot_exponent", l.spotExponent, 0.0, 128.0, "the spot exponent must be in [0, 128]");
    if (const toml::node* n = r.node("spot_cutoff")) {
        std::optional<double> v =
            n->is_integer() ? std::optional<double>(static_cast<double>(*n->value<std::int64_t>()))
                            : n->value_exact<double>();
        if (!v)
            r.error(n->source(), "'" + r.where("spot_cutoff") + "' must be a number");
        else if (!((*v >= 0.0 && *v <= 90.0) || *v == 180.0))
            r.error(n->source(), "'" + r.where("spot_cutoff") +
                                     "' is out of range: a spot cutoff "
                                     "must be in [0, 90], or 180 (no spot)");
        else
            l.spotCutoff = *v;
    }
    const double most = kMaxMagnitude;
    r.number("constant_attenuation", l.constantAttenuation, 0.0, most, "it must be in [0, 1e6]");
    r.number("linear_attenuation", l.linearAttenuation, 0.0, most, "it must be in [0, 1e6]");
    r.number("quadratic_attenuation", l.quadraticAttenuation, 0.0, most, "it must be in [0, 1e6]");
    if (l.position.w != 0.0 && l.constantAttenuation == 0.0 && l.linearAttenuation == 0.0 &&
        l.quadraticAttenuation == 0.0)
        r.error(r.has("constant_attenuation") ? "constant_attenuation" : "position",
                "the attenuation coefficients of a positional light are all 0: its attenuation "
                "1 / (k_c + k_l d + k_q d^2) is undefined");
    if (std::abs(l.position.x) + std::abs(l.position.y) + std::abs(l.position.z) == 0.0 &&
        l.position.w == 0.0)
        r.error("position", "a directional light (w = 0) needs a non-zero direction");
    r.finish();
}

void readShape(TableReader& r, Object& o, const std::string& shapeName) {
    if (shapeName == "torus") {
        Torus t;
        r.number("R1", t.R1, 1e-9, kMaxMagnitude, "R1 must be in (0, 1e6]");
        r.number("R2", t.R2, 1e-9, kMaxMagnitude, "R2 must be in (0, 1e6]");
        r.integer("N1", t.N1, 3, 4096);
        r.integer("N2", t.N2, 3, 4096);
        o.shape = t;
    } else if (shapeName == "sphere") {
        Sphere s;
        r.number("radius", s.radius, 1e-9, kMaxMagnitude, "the radius must be in (0, 1e6]");
        r.integer("slices", s.slices, 3, 4096);
        r.integer("stacks", s.stacks, 2, 4096);
        o.shape = s;
    } else if (shapeName == "quad") {
        Quad q;
        std::vector<double> v;
        if (r.numbers("size", v, 2, 0, 1e-9, kMaxMagnitude)) q.size = {v[0], v[1]};
        r.choice<Diagonal>(
            "diagonal", q.diagonal,
            {{"bl-tr", Diagonal::bottomLeftToTopRight}, {"tl-br", Diagonal::topLeftToBottomRight}});
        o.shape = q;
    } else if (shapeName == "plane") {
        PlaneGrid p;
        std::vector<double> v;
        if (r.numbers("size", v, 2, 0, 1e-9, kMaxMagnitude)) p.size = {v[0], v[1]};
        if (r.numbers("cells", v, 2, 0, 1, 4096)) {
            if (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]))
                r.error("cells", "'" + r.where("cells") + "' must hold integers");
            p.cellsX = static_cast<int>(v[0]);
            p.cellsY = static_cast<int>(v[1]);
        }
        o.shape = p;
    }
}

void readTexture(TableReader& parent, const std::string& key, const toml::table& table, Texture& t,
                 bool isNormalMap) {
    TableReader r(table, parent.where(key), parent.errors(), parent.path());
    std::string source = "checker";
    r.choice<std::string>("source", source,
                          {{"checker", "checker"}, {"gradient", "gradient"}, {"file", "file"}});
    if (source == "checker") {
        CheckerImage ch;
        std::vector<double> v;
        if (r.numbers("squares", v, 2, 0, 1, 4096)) {
            ch.squaresX = static_cast<int>(v[0]);
            ch.squaresY = static_cast<int>(v[1]);
            if (v[0] != ch.squaresX || v[1] != ch.squaresY)
                r.error("squares", "'" + r.where("squares") + "' must hold integers");
        }
        r.color("color0", ch.color0);
        r.color("color1", ch.color1);
        t.source = ch;
    } else if (source == "gradient") {
        GradientImage g;
        r.color("bottom_left", g.bottomLeft);
        r.color("bottom_right", g.bottomRight);
        r.color("top_left", g.topLeft);
        r.color("top_right", g.topRight);
        t.source = g;
    } else {
        FileImage f;
        if (!r.has("path"))
            r.error("path", "'" + r.where("path") + "' is missing: a file texture needs a path");
        r.string("path", f.path);
        if (const toml::node* n = r.node("path")) f.where = r.location(n->source());
        t.source = f;
        for (const char* k : {"width", "height"})
            r.unused(k, "a file texture takes the size of its image");
    }
    for (const char* k : {"squares", "color0", "color1"})
        r.unused(k, "it belongs to a checker texture");
    for (const char* k : {"bottom_left", "bottom_right", "top_left", "top_right"})
        r.unused(k, "it belongs to a gradient texture");
    r.unused("path", "it belongs to a file texture");
    r.integer("width", t.width, 1, 4096);
    r.integer("height", t.height, 1, 4096);
    r.choice<TexelFormat>("format", t.format,
                          {{"rgb", TexelFormat::rgb}, {"rgba", TexelFormat::rgba}});
    if (const toml::node* n = r.node("unpack_alignment")) {
        auto v = n->value_exact<std::int64_t>();
        if (!v || (*v != 1 && *v != 2 && *v != 4 && *v != 8))
            r.error(n->source(), "'" + r.where("unpack_alignment") +
                                     "' must be 1, 2, 4 or 8 (GL_UNPACK_ALIGNMENT)");
        else
            t.unpackAlignment = static_cast<int>(*v);
    }
    const std::vector<std::pair<std::string, TextureFilter>> filters = {
        {"nearest", TextureFilter::nearest}, {"linear", TextureFilter::linear}};
    r.choice<TextureFilter>("min_filter", t.minFilter, filters);
    r.choice<TextureFilter>("mag_filter", t.magFilter, filters);
    const std::vector<std::pair<std::string, TextureWrap>> wraps = {
        {"repeat", TextureWrap::repeat},
        {"clamp_to_edge", TextureWrap::clampToEdge},
        {"mirrored_repeat", TextureWrap::mirroredRepeat}};
    r.choice<TextureWrap>("wrap_s", t.wrapS, wraps);
    r.choice<TextureWrap>("wrap_t", t.wrapT, wraps);
    if (isNormalMap)
        r.unused("env_mode", "a normal map gives normals, not colors");
    else
        r.choice<TextureEnvMode>(
            "env_mode", t.envMode,
            {{"modulate", TextureEnvMode::modulate}, {"replace", TextureEnvMode::replace}});
    r.finish();
}

void readObject(TableReader& r, Object& o, const Case& c) {
    std::string shapeName;
    if (!r.has("shape"))
        r.error("shape", "'" + r.where("shape") + "' is missing: an object needs a shape");
    r.string("shape", shapeName);
    static const std::set<std::string> shapes = {"torus", "sphere", "quad", "plane"};
    if (r.has("shape") && !shapes.count(shapeName))
        r.error("shape", "'" + r.where("shape") +
                             "' must be one of \"torus\", \"sphere\", \"quad\", \"plane\"");
    readShape(r, o, shapeName);
    r.vec3("translate", o.transform.translate);
    std::vector<double> rot;
    if (r.numbers("rotate", rot, 4)) {
        o.transform.rotateDegrees = rot[0];
        o.transform.rotateAxis = {rot[1], rot[2], rot[3]};
        if (length(o.transform.rotateAxis) == 0.0)
            r.error("rotate",
                    "'" + r.where("rotate") + "' = [angle, x, y, z] needs a non-zero axis");
    }
    r.vec3("scale", o.transform.scale);
    std::vector<double> v2;
    if (r.numbers("texcoord_scale", v2, 2)) o.texcoordScale = {v2[0], v2[1]};
    if (r.numbers("texcoord_offset", v2, 2)) o.texcoordOffset = {v2[0], v2[1]};
    if (const toml::table* t = r.table("texture")) {
        Texture tex;
        readTexture(r, "texture", *t, tex, false);
        o.texture = tex;
    }
    if (c.render.lighting && c.render.shadeModel == ShadeModel::phong) {
        if (const toml::table* t = r.table("normal_map")) {
            Texture tex;
            readTexture(r, "normal_map", *t, tex, true);
            o.normalMap = tex;
        }
    }
    r.unused("normal_map", "a normal map needs lighting with render.shade_model = \"phong\"");
    if (c.render.lighting) {
        if (const toml::table* t = r.table("material")) readMaterial(r, "material", *t, o.material);
        if (c.lightModel.twoSide) {
            if (const toml::table* t = r.table("back_material")) {
                Material back;
                readMaterial(r, "back_material", *t, back);
                o.backMaterial = back;
            }
        }
        r.unused("back_material", "it is used only with light_model.two_side = true");
        r.unused("color", "with lighting on, the color comes from the material");
    } else {
        r.color("color", o.color);
        r.unused("material", "lighting is off (render.lighting = false)");
        r.unused("back_material", "lighting is off (render.lighting = false)");
    }
    r.finish();
}

void readCamera(TableReader& r, Camera& cam) {
    std::string projection = "ortho";
    r.choice<std::string>("projection", projection,
                          {{"perspective", "perspective"}, {"ortho", "ortho"}});
    if (projection == "perspective") {
        Perspective p;
        r.number("fovy", p.fovyDegrees, 1e-6, 179.999,
                 "the field of view must be in (0, 180) degrees");
        r.number("near", p.near, 1e-9, kMaxMagnitude, "near must be in (0, 1e6]");
        r.number("far", p.far, 1e-9, kMaxMagnitude, "far must be in (0, 1e6]");
        if (p.far <= p.near)
            r.error(r.has("far") ? "far" : "near", "far must be greater than near");
        for (const char* k : {"left", "right", "bottom", "top"})
            r.unused(k, "it belongs to an orthographic camera");
        cam.projection = p;
    } else {
        Orthographic o;
        const double big = kMaxMagnitude;
        r.number("left", o.left, -big, big, "it must be in [-1e6, 1e6]");
        r.number("right", o.right, -big, big, "it must be in [-1e6, 1e6]");
        r.number("bottom", o.bottom, -big, big, "it must be in [-1e6, 1e6]");
        r.number("top", o.top, -big, big, "it must be in [-1e6, 1e6]");
        r.number("near", o.near, -big, big, "it must be in [-1e6, 1e6]");
        r.number("far", o.far, -big, big, "it must be in [-1e6, 1e6]");
        if (o.left == o.right) r.error("right", "left and right must differ");
        if (o.bottom == o.top) r.error("top", "bottom and top must differ");
        if (o.near == o.far) r.error("far", "near and far must differ");
        r.unused("fovy", "it belongs to a perspective camera");
        cam.projection = o;
    }
    r.vec3("eye", cam.eye);
    r.vec3("center", cam.center);
    r.vec3("up", cam.up);
    if (length(cam.center - cam.eye) == 0.0)
        r.error("center", "the camera's eye and center coincide");
    else if (length(cross(cam.center - cam.eye, cam.up)) == 0.0)
        r.error("up", "the camera's up vector is parallel to its view direction");
    r.finish();
}

// An array of numbers (integers or floats), or nullopt.
std::optional<std::vector<double>> numbersOf(const toml::array& a) {
    std::vector<double> v;
    for (const toml::node& e : a) {
        if (e.is_integer())
            v.push_back(static_cast<double>(*e.value<std::int64_t>()));
        else if (e.is_floating_point() && std::isfinite(*e.value<double>()))
            v.push_back(*e.value<double>());
        else
            return std::nullopt;
    }
    return v;
}

// A negative case's [perturb] table: each key names a parameter (perturbation.h), each
// value is what the reference renders it with. Checked against the parsed case, so that a
// bad key or value is reported where it is written.
void readPerturbations(TableReader& r, Case& c, std::vector<Error>& errors) {
    const toml::table* t = r.table("perturb");
    if (!t) return;
    if (c.expect != Expectation::fail) {
        r.error("perturb",
                "'perturb' is unused: it belongs to a negative case (expect = \"fail\")");
        return;
    }
    if (t->empty()) r.error("perturb", "'perturb' is empty: a negative case changes something");
    Case scratch = c;
    PrecisionProfile profile;
    for (const auto& [key, node] : *t) {
        Perturbation p{std::string(key.str()), 0.0, r.location(key.source())};
        if (node.is_integer())
            p.value = static_cast<double>(*node.value<std::int64_t>());
        else if (node.is_floating_point())
            p.value = *node.value<double>();
        else if (node.is_string())
            p.value = *node.value<std::string>();
        else if (node.is_boolean())
            p.value = *node.value<bool>();
        else if (const toml::array* a = node.as_array(); a && numbersOf(*a))
            p.value = *numbersOf(*a);
        else {
            errors.push_back(Error{"'perturb." + p.key +
                                       "' must be a number, a string, true or false, or an "
                                       "array of numbers" +
                                       (node.is_table() ? " (write a dotted key in quotes: \"" +
                                                              p.key + ".<key>\" = value)"
                                                        : ""),
                                   p.where});
            continue;
        }
        Result<std::string> applied = applyPerturbation(p, scratch, profile);
        if (!applied) {
            errors.push_back(Error{"perturb: " + applied.error().message, p.where});
            continue;
        }
        c.perturbations.push_back(p);
    }
}

Case readCase(const toml::table& root, const std::string& path, const std::string& id,
              std::vector<Error>& errors) {
    Case c;
    c.id = id;
    c.path = path;
    TableReader r(root, "", errors, path);
    r.string("summary", c.summary);
    r.choice<Expectation>("expect", c.expect,
                          {{"pass", Expectation::pass}, {"fail", Expectation::fail}});

    if (const toml::table* t = r.table("image")) {
        TableReader ir(*t, "image", errors, path);
        ir.integer("width", c.width, 1, 4096);
        ir.integer("height", c.height, 1, 4096);
        ir.color("background", c.background);
        ir.finish();
    }
    std::optional<toml::source_region> frontFaceAt;
    if (const toml::table* t = r.table("render")) {
        TableReader rr(*t, "render", errors, path);
        rr.boolean("lighting", c.render.lighting);
        rr.boolean("depth_test", c.render.depthTest);
        if (c.render.depthTest)
            rr.choice<DepthFunc>("depth_func", c.render.depthFunc, depthFuncNames());
        rr.unused("depth_func", "the depth test is off (render.depth_test = false)");
        rr.choice<FrontFace>("front_face", c.render.frontFace, frontFaceNames());
        if (rr.has("front_face")) frontFaceAt = t->get("front_face")->source();
        rr.choice<ShadeModel>("shade_model", c.render.shadeModel,
                              {{"flat", ShadeModel::flat},
                               {"smooth", ShadeModel::smooth},
                               {"phong", ShadeModel::phong}});
        rr.choice<TexcoordInterpolation>("texcoord_interpolation", c.render.texcoordInterpolation,
                                         {{"perspective", TexcoordInterpolation::perspective},
                                          {"affine", TexcoordInterpolation::affine}});
        if (c.render.lighting) {
            rr.choice<SpecularModel>(
                "specular_model", c.render.specularModel,
                {{"blinn-phong", SpecularModel::blinnPhong}, {"phong", SpecularModel::phong}});
            rr.choice<DiffuseFalloff>("diffuse_falloff", c.render.diffuseFalloff,
                                      {{"attenuation", DiffuseFalloff::attenuation},
                                       {"inverse-distance", DiffuseFalloff::inverseDistance}});
            rr.choice<SpotFactor>(
                "spot_factor", c.render.spotFactor,
                {{"exponent", SpotFactor::exponent}, {"lecture", SpotFactor::lecture}});
        }
        for (const char* k : {"specular_model", "diffuse_falloff", "spot_factor"})
            rr.unused(k, "lighting is off (render.lighting = false)");
        rr.finish();
    }
    if (const toml::table* t = r.table("camera")) {
        TableReader cr(*t, "camera", errors, path);
        readCamera(cr, c.camera);
    }
    if (c.render.lighting) {
        if (const toml::table* t = r.table("light_model")) {
            TableReader lr(*t, "light_model", errors, path);
            lr.color("ambient", c.lightModel.ambient);
            lr.boolean("local_viewer", c.lightModel.localViewer);
            lr.boolean("two_side", c.lightModel.twoSide);
            lr.choice<ColorControl>("color_control", c.lightModel.colorControl,
                                    {{"single", ColorControl::singleColor},
                                     {"separate_specular", ColorControl::separateSpecular}});
            lr.finish();
        }
        if (const toml::array* lights = r.arrayOfTables("lights")) {
            if (lights->size() > static_cast<std::size_t>(kMaxLights))
                r.error("lights",
                        "at most " + std::to_string(kMaxLights) + " lights (GL_LIGHT0..7)");
            int i = 0;
            for (const toml::node& n : *lights) {
                if (i >= kMaxLights) break;
                Light l = Light::defaults(i);
                TableReader lr(*n.as_table(), "lights[" + std::to_string(i) + "]", errors, path);
                readLight(lr, l);
                c.lights.push_back(l);
                ++i;
            }
        }
    } else {
        r.unused("lights", "lighting is off (set render.lighting = true)");
        r.unused("light_model", "lighting is off (set render.lighting = true)");
    }
    if (const toml::array* objects = r.arrayOfTables("objects")) {
        int i = 0;
        for (const toml::node& n : *objects) {
            Object o;
            TableReader orr(*n.as_table(), "objects[" + std::to_string(i++) + "]", errors, path);
            readObject(orr, o, c);
            c.objects.push_back(o);
        }
    }
    if (c.objects.empty() && errors.empty())
        r.error(root.source(), "a case needs at least one [[objects]] entry");
    // The suite never culls: the front face matters only to two-sided lighting.
    if (frontFaceAt && !(c.render.lighting && c.lightModel.twoSide))
        r.error(*frontFaceAt,
                "'render.front_face' is unused: the suite never culls, so the front face "
                "matters only to two-sided lighting (light_model.two_side = true)");
    for (const LimitBreach& b : limitBreaches(c)) r.error(b.key, b.message);
    readPerturbations(r, c, errors);
    r.finish();
    return c;
}

// The first problem, carrying the others.
Error firstOf(std::vector<Error> errors) {
    Error first = std::move(errors.front());
    first.further.assign(std::make_move_iterator(errors.begin() + 1),
                         std::make_move_iterator(errors.end()));
    return first;
}

// toml++ places an error at the end of a text that ends in a newline past the end of its
// last line ("a = [1\n": 1:8, with "\r\n": 1:9): such a column is put back just after the
// line's last character. Columns count code points, as toml++ does.
int columnOnLine(const std::string& text, int line, int column) {
    std::size_t begin = 0;
    for (int l = 1; l < line; ++l) {
        begin = text.find('\n', begin);
        if (begin == std::string::npos) return column;
        ++begin;
    }
    std::size_t end = std::min(text.find('\n', begin), text.size());
    if (end > begin && text[end - 1] == '\r') --end;
    const auto codePoints = std::count_if(text.begin() + static_cast<std::ptrdiff_t>(begin),
                                          text.begin() + static_cast<std::ptrdiff_t>(end),
                                          [](char ch) { return (ch & 0xC0) != 0x80; });
    return static_cast<int>(std::min<std::ptrdiff_t>(column, codePoints + 1));
}

}  // namespace

Result<Case> parseCaseText(const std::string& text, const std::string& path,
                           const std::string& id) {
    // Debian's toml++ is built with exceptions: the parse error is caught here and returned.
    toml::table root;
    try {
        root = toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        const int line = static_cast<int>(e.source().begin.line);
        return Error{
            "TOML syntax error: " + std::string(e.description()),
            {path, line, columnOnLine(text, line, static_cast<int>(e.source().begin.column))}};
    }
    std::vector<Error> errors;
    Case c = readCase(root, path, id, errors);
    if (!errors.empty()) return firstOf(std::move(errors));
    return c;
}

Result<Case> parseCaseFile(const std::string& path, const std::string& id) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{"cannot open the file", {path, 1, 1}};
    std::ostringstream text;
    text << in.rdbuf();
    return parseCaseText(text.str(), path, id);
}

Result<std::vector<CaseFile>> findCaseFiles(const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return Error{"not a folder of cases", {dir}};
    std::vector<CaseFile> files;
    // Every query here takes an error_code: a name that cannot be examined (a symbolic link
    // to itself, ELOOP; a dangling link) must not throw out of the walk. Such a *.toml is
    // still a case file, so that reading it reports the file and the run goes on.
    const auto options = fs::directory_options::skip_permission_denied;
    for (fs::recursive_directory_iterator it(dir, options, ec), end; !ec && it != end;
         it.increment(ec)) {
        if (it->path().extension() != ".toml") continue;
        std::error_code entry;
        const bool regular = it->is_regular_file(entry);
        const bool brokenLink = entry && it->is_symlink(entry);
        if (!regular && !brokenLink) continue;
        // The walk names each entry dir / ...: lexically relative, never resolving a link.
        fs::path rel = it->path().lexically_relative(dir).replace_extension();
        std::string id;
        for (const fs::path& part : rel) id += (id.empty() ? "" : ".") + part.string();
        files.push_back({id, it->path().string()});
    }
    if (ec) return Error{ec.message(), {dir}};
    std::sort(files.begin(), files.end(),
              [](const CaseFile& a, const CaseFile& b) { return a.id < b.id; });
    return files;
}

}  // namespace shadecheck
