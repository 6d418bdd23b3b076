#include "stress_pieces.h"

#include <cmath>
#include <numbers>

namespace shadecheck::stress {

Vec4d color(SceneRandom& r, double lo, double hi) {
    return {r.grid(lo, hi, 1.0 / 64), r.grid(lo, hi, 1.0 / 64), r.grid(lo, hi, 1.0 / 64), 1.0};
}

Vec4d byteColor(SceneRandom& r) {
    auto byte = [&r] { return r.integer(0, 255) / 255.0; };
    return {byte(), byte(), byte(), r.chance(0.7) ? 1.0 : byte()};
}

Vec3d direction(SceneRandom& r) {
    for (;;) {
        Vec3d d{r.grid(-1, 1, 0.125), r.grid(-1, 1, 0.125), r.grid(-1, 1, 0.125)};
        if (length(d) > 0.25) return d;
    }
}

Camera cameraAround(SceneRandom& r, const Vec3d& center, double distance) {
    const double degree = std::numbers::pi / 180.0;
    const double azimuth = r.grid(0, 359, 1) * degree, elevation = r.grid(-60, 60, 1) * degree;
    Camera cam;
    cam.center = center;
    cam.eye = center + Vec3d{std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                             std::cos(elevation) * std::cos(azimuth)} *
                           distance;
    Perspective p;
    p.fovyDegrees = r.grid(25, 60, 0.5);
    p.near = distance * r.grid(0.0625, 0.25, 1.0 / 64);
    p.far = distance * r.grid(2, 6, 0.25);
    cam.projection = p;
    return cam;
}

Light randomLight(SceneRandom& r, int index) {
    Light l = Light::defaults(index);
    l.space = r.chance(0.5) ? LightSpace::world : LightSpace::eye;
    if (r.chance(0.4)) {
        const Vec3d d = direction(r);
        l.position = {d.x, d.y, d.z, 0.0};
    } else {
        const Vec3d p = direction(r) * r.grid(2, 6, 0.25);
        l.position = {p.x, p.y, p.z, 1.0};
        l.constantAttenuation = r.grid(0.25, 1.5, 1.0 / 16);
        l.linearAttenuation = r.chance(0.5) ? r.grid(0, 0.25, 1.0 / 64) : 0.0;
        l.quadraticAttenuation = r.chance(0.3) ? r.grid(0, 0.0625, 1.0 / 256) : 0.0;
        if (r.chance(0.3)) {
            l.spotDirection = direction(r);
            l.spotCutoff = r.grid(5, 90, 0.5);
            l.spotExponent = r.grid(0, 128, 0.25);
        }
    }
    l.ambient = color(r, 0, 0.25);
    l.diffuse = color(r, 0, 1);
    l.specular = color(r, 0, 1);
    return l;
}

Material randomMaterial(SceneRandom& r) {
    Material m;
    m.ambient = color(r, 0, 1);
    m.diffuse = color(r, 0, 1);
    if (r.chance(0.2)) m.diffuse.w = r.grid(0, 1, 1.0 / 64);
    m.specular = color(r, 0, 1);
    m.emission = r.chance(0.2) ? color(r, 0, 0.25) : Vec4d{0, 0, 0, 1};
    m.shininess = r.grid(0, 128, 0.25);
    return m;
}

// A checker or gradient of random size (written to `width`, `height`), or a file.
TextureSource randomSource(SceneRandom& r, const std::vector<std::string>& files, int& width,
                           int& height) {
    const int source = r.integer(0, files.empty() ? 1 : 2);
    if (source == 0) {
        CheckerImage ch;
        ch.squaresX = r.integer(1, 8);
        ch.squaresY = r.integer(1, 8);
        ch.color0 = byteColor(r);
        ch.color1 = byteColor(r);
        width = r.integer(1, 16);
        height = r.integer(1, 16);
        return ch;
    }
    if (source == 1) {
        // At most 2 texels a side: every texel is a corner, an exact byte (a wider gradient
        // blends corners into texels that may lie on a rounding tie).
        GradientImage g{byteColor(r), byteColor(r), byteColor(r), byteColor(r)};
        width = r.integer(1, 2);
        height = r.integer(1, 2);
        return g;
    }
    return FileImage{r.pick(files), {}};
}

Texture randomTexture(SceneRandom& r, const std::vector<std::string>& files) {
    int width = 8, height = 8;
    Texture t;
    t.source = randomSource(r, files, width, height);
    t.width = width;
    t.height = height;
    t.format = r.chance(0.5) ? TexelFormat::rgb : TexelFormat::rgba;
    t.unpackAlignment = r.pick(std::vector<int>{1, 2, 4, 8});
    const std::vector<TextureFilter> filters = {TextureFilter::nearest, TextureFilter::linear};
    t.minFilter = r.pick(filters);
    t.magFilter = r.pick(filters);
    const std::vector<TextureWrap> wraps = {TextureWrap::repeat, TextureWrap::clampToEdge,
                                            TextureWrap::mirroredRepeat};
    t.wrapS = r.pick(wraps);
    t.wrapT = r.pick(wraps);
    t.envMode = r.chance(0.7) ? TextureEnvMode::modulate : TextureEnvMode::replace;
    return t;
}

Object randomObject(SceneRandom& r, const std::vector<std::string>& files) {
    Object o;
    switch (r.integer(0, 3)) {
        case 0:
            o.shape = Torus{r.grid(0.5, 1.25, 1.0 / 16), r.grid(0.125, 0.4375, 1.0 / 32),
                            r.integer(6, 32), r.integer(4, 16)};
            break;
        case 1:
            o.shape = Sphere{r.grid(0.5, 1.25, 1.0 / 16), r.integer(6, 24), r.integer(3, 16)};
            break;
        case 2:
            o.shape = Quad{
                {r.grid(0.5, 3, 0.125), r.grid(0.5, 3, 0.125)},
                r.chance(0.5) ? Diagonal::bottomLeftToTopRight : Diagonal::topLeftToBottomRight};
            break;
        default:
            o.shape = PlaneGrid{
                {r.grid(0.5, 3, 0.125), r.grid(0.5, 3, 0.125)}, r.integer(1, 6), r.integer(1, 6)};
    }
    Transform& t = o.transform;
    t.translate = {r.grid(-0.75, 0.75, 1.0 / 32), r.grid(-0.75, 0.75, 1.0 / 32),
                   r.grid(-0.75, 0.75, 1.0 / 32)};
    t.rotateDegrees = r.grid(0, 359, 1);
    t.rotateAxis = direction(r);
    const double s = r.grid(0.5, 1.5, 1.0 / 16);
    t.scale = r.chance(0.7) ? Vec3d{s, s, s}
                            : Vec3d{s, r.grid(0.5, 1.5, 1.0 / 16), r.grid(0.5, 1.5, 1.0 / 16)};
    o.material = randomMaterial(r);
    o.color = color(r, 0, 1);
    if (r.chance(0.45)) {
        o.texture = randomTexture(r, files);
        o.texcoordScale = {r.grid(0.5, 4, 0.25), r.grid(0.5, 4, 0.25)};
        o.texcoordOffset = {r.grid(-1, 1, 0.125), r.grid(-1, 1, 0.125)};
    }
    return o;
}

Case ordinaryScene(SceneRandom& r, const std::vector<std::string>& files) {
    Case c;
    c.width = r.integer(32, 96);
    c.height = r.integer(32, 96);
    c.background = r.chance(0.5) ? Vec4d{0, 0, 0, 0} : color(r, 0, 1);
    c.camera = cameraAround(r, {0, 0, 0}, r.grid(3, 7, 1.0 / 16));
    if (r.chance(0.2)) {  // orthographic, the same view
        const double half = r.grid(1, 3, 0.125);
        const double aspect = static_cast<double>(c.width) / c.height;
        c.camera.projection = Orthographic{-half * aspect,
                                           half * aspect,
                                           -half,
                                           half,
                                           std::get<Perspective>(c.camera.projection).near,
                                           20};
    }
    RenderState& rs = c.render;
    rs.lighting = r.chance(0.85);
    rs.depthTest = r.chance(0.8);
    if (rs.depthTest)
        rs.depthFunc = r.chance(0.8) ? r.pick(std::vector{DepthFunc::less, DepthFunc::lequal})
                                     : r.pick(std::vector{DepthFunc::always, DepthFunc::greater,
                                                          DepthFunc::notequal, DepthFunc::gequal});
    rs.shadeModel = r.pick(
        std::vector{ShadeModel::smooth, ShadeModel::smooth, ShadeModel::flat, ShadeModel::phong});
    if (r.chance(0.1)) rs.texcoordInterpolation = TexcoordInterpolation::affine;
    if (rs.lighting) {
        if (r.chance(0.1)) rs.specularModel = SpecularModel::phong;
        if (r.chance(0.1)) rs.diffuseFalloff = DiffuseFalloff::inverseDistance;
        if (r.chance(0.1)) rs.spotFactor = SpotFactor::lecture;
        c.lightModel.ambient = color(r, 0, 0.5);
        c.lightModel.localViewer = r.chance(0.5);
        c.lightModel.twoSide = r.chance(0.3);
        if (c.lightModel.twoSide && r.chance(0.5)) rs.frontFace = FrontFace::cw;
        if (r.chance(0.3)) c.lightModel.colorControl = ColorControl::separateSpecular;
        const int lights = r.integer(1, 3);
        for (int i = 0; i < lights; ++i) c.lights.push_back(randomLight(r, i));
    }
    const int objects = r.integer(1, 2);
    for (int i = 0; i < objects; ++i) {
        Object o = randomObject(r, files);
        if (c.lightModel.twoSide && r.chance(0.5)) o.backMaterial = randomMaterial(r);
        if (rs.lighting && rs.shadeModel == ShadeModel::phong && r.chance(0.2)) {
            Texture map = randomTexture(r, {});
            o.normalMap = map;
        }
        c.objects.push_back(std::move(o));
    }
    return c;
}

}  // namespace shadecheck::stress
