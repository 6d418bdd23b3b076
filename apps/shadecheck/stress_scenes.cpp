#include "stress_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "stress_pieces.h"

namespace shadecheck {

namespace {

using namespace stress;

constexpr double kDegree = std::numbers::pi / 180.0;

std::string text(double v) {
    char s[32];
    std::snprintf(s, sizeof s, "%g", v);
    return s;
}

// A quad (or a plane of 2^k cells a side) of side 2^k in the xy plane at the origin, normal +z.
Object flatObject(SceneRandom& r, const std::vector<std::string>& files) {
    Object o = randomObject(r, files);
    const double side = std::ldexp(1.0, r.integer(0, 2));
    if (r.chance(0.5))
        o.shape = Quad{{side, side}, Diagonal::bottomLeftToTopRight};
    else
        o.shape = PlaneGrid{{side, side}, 1 << r.integer(0, 3), 1 << r.integer(0, 3)};
    o.transform = {};
    return o;
}

void lit(Case& c) {
    c.render.lighting = true;
    if (c.lights.empty()) c.lights.push_back(Light::defaults(0));
}

// The eye `eyeDegrees` above the plane z = 0 of a quad, a light `lightDegrees` above it (0:
// in the plane, n . l = 0 exactly).
void grazing(SceneRandom& r, Case& c, const std::vector<std::string>& files) {
    lit(c);
    c.objects = {flatObject(r, files)};
    const double eyeDegrees = r.grid(0.25, 4, 0.25);
    const double lightDegrees = r.chance(0.25) ? 0.0 : r.grid(0.125, 2, 0.125);
    const double d = r.grid(3, 6, 0.25), az = r.grid(0, 359, 1) * kDegree;
    Camera& cam = c.camera;
    cam.center = {0, 0, 0};
    cam.eye = Vec3d{std::cos(az) * std::cos(eyeDegrees * kDegree),
                    std::sin(az) * std::cos(eyeDegrees * kDegree), std::sin(eyeDegrees * kDegree)} *
              d;
    cam.up = {0, 0, 1};
    cam.projection = Perspective{r.grid(20, 50, 0.5), d / 8, d * 4};
    Light& l = c.lights.front();
    const double laz = r.grid(0, 359, 1) * kDegree, e = lightDegrees * kDegree;
    l.space = LightSpace::world;
    l.position = {std::cos(laz) * std::cos(e), std::sin(laz) * std::cos(e), std::sin(e), 0.0};
    l.spotCutoff = 180;
    l.specular = {1, 1, 1, 1};
    c.summary = "eye " + text(eyeDegrees) + " degrees and a directional light " +
                text(lightDegrees) + " degrees above a plane";
}

// Every length of the scene times k: camera, projection, objects, positional lights (their
// attenuation kept where it stays within the limits).
void scaleScene(Case& c, double k) {
    Camera& cam = c.camera;
    cam.eye = cam.eye * k;
    cam.center = cam.center * k;
    if (auto* p = std::get_if<Perspective>(&cam.projection)) {
        p->near *= k;
        p->far *= k;
    } else {
        auto& o = std::get<Orthographic>(cam.projection);
        for (double* v : {&o.left, &o.right, &o.bottom, &o.top, &o.near, &o.far}) *v *= k;
    }
    for (Object& o : c.objects) {
        o.transform.translate = o.transform.translate * k;
        o.transform.scale = o.transform.scale * k;
    }
    for (Light& l : c.lights) {
        if (l.position.w == 0.0) continue;
        l.position = {l.position.x * k, l.position.y * k, l.position.z * k, 1.0};
        l.linearAttenuation = l.linearAttenuation / k <= 1e6 ? l.linearAttenuation / k : 0.0;
        l.quadraticAttenuation =
            l.quadraticAttenuation / (k * k) <= 1e6 ? l.quadraticAttenuation / (k * k) : 0.0;
    }
}

// The largest length scaleScene multiplies.
double largestLength(const Case& c) {
    double m = 0.0;
    auto take = [&m](const Vec3d& v) {
        m = std::max({m, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    };
    take(c.camera.eye);
    take(c.camera.center);
    if (const auto* p = std::get_if<Perspective>(&c.camera.projection))
        m = std::max(m, p->far);
    else
        m = std::max(m, std::abs(std::get<Orthographic>(c.camera.projection).far));
    for (const Object& o : c.objects) {
        take(o.transform.translate);
        take(o.transform.scale);
    }
    for (const Light& l : c.lights)
        if (l.position.w != 0.0) take(l.position.xyz());
    return m;
}

void tiny(SceneRandom& r, Case& c) {
    const int e = r.integer(14, 20);
    scaleScene(c, std::ldexp(1.0, -e));
    c.summary = "a random scene scaled by 2^-" + std::to_string(e);
}

// Scaled up by a power of two, or the whole scene moved to a world origin far away (the
// drivers' float32 modelview then carries the offset), both within the 1e6 limit.
void huge(SceneRandom& r, Case& c) {
    const int most = static_cast<int>(std::floor(std::log2(1e6 / largestLength(c))));
    if (r.chance(0.5)) {
        const int e = r.integer(std::max(1, most - 6), most);
        scaleScene(c, std::ldexp(1.0, e));
        c.summary = "a random scene scaled by 2^" + std::to_string(e);
        return;
    }
    const double offset = std::ldexp(1.0, r.integer(10, 19));  // at most 5.2e5
    const Vec3d t = Vec3d{r.grid(-1, 1, 0.5), r.grid(-1, 1, 0.5), 1.0} * offset;
    c.camera.eye = c.camera.eye + t;
    c.camera.center = c.camera.center + t;
    for (Object& o : c.objects) o.transform.translate = o.transform.translate + t;
    for (Light& l : c.lights)
        if (l.space == LightSpace::world && l.position.w != 0.0)
            l.position = {l.position.x + t.x, l.position.y + t.y, l.position.z + t.z, 1.0};
    c.summary = "a random scene moved by " + text(t.x) + ", " + text(t.y) + ", " + text(t.z);
}

void shininess(SceneRandom& r, Case& c) {
    lit(c);
    const int kind = r.integer(0, 2);
    const double s = kind == 0   ? 128.0
                     : kind == 1 ? r.grid(96, 128, 0.25)
                                 : r.grid(128.25, 4096, 0.25);
    for (Object& o : c.objects) {
        o.material.shininess = s;
        o.material.specular = color(r, 0.5, 1);
    }
    for (Light& l : c.lights) l.specular = color(r, 0.5, 1);
    c.summary =
        "shininess " + text(s) + (s > 128 ? " (beyond GL's 128: the reference and GLSL)" : "");
}

// A textured quad facing the camera, its coordinates offset to 1e3..1e4 or scaled to 1e4.
void repeat(SceneRandom& r, Case& c, const std::vector<std::string>& files) {
    Object o = flatObject(r, files);
    o.texture = randomTexture(r, files);
    const std::vector<TextureWrap> wraps = {TextureWrap::repeat, TextureWrap::mirroredRepeat};
    o.texture->wrapS = r.pick(wraps);
    o.texture->wrapT = r.pick(wraps);
    if (r.chance(0.6)) {
        o.texcoordOffset = {r.grid(1000, 10000, 1), r.grid(1000, 10000, 1)};
        o.texcoordScale = {r.grid(0.5, 4, 0.25), r.grid(0.5, 4, 0.25)};
    } else {
        o.texcoordOffset = {0, 0};
        const double s = r.grid(1000, 10000, 1000);
        o.texcoordScale = {s, s};
    }
    c.objects = {o};
    c.camera = cameraAround(r, {0, 0, 0}, r.grid(2, 4, 0.25));
    c.camera.eye.z = std::abs(c.camera.eye.z) + 0.5;  // in front of the quad
    c.summary = "texture coordinates from " + text(o.texcoordOffset.x) + " (scale " +
                text(o.texcoordScale.x) + "), wrap " +
                (o.texture->wrapS == TextureWrap::repeat ? "repeat" : "mirrored_repeat");
}

// A floor reaching behind the eye (its triangles cross the near plane), or a quad in the
// near plane itself, or tilted through it.
void nearPlane(SceneRandom& r, Case& c, const std::vector<std::string>& files) {
    const double near = std::ldexp(1.0, -r.integer(1, 4));
    Object o = flatObject(r, files);
    if (r.chance(0.5)) {
        const double h = r.grid(0.25, 2, 0.125);
        o.shape = PlaneGrid{{16, 16}, 1 << r.integer(0, 3), 1 << r.integer(0, 3)};
        o.transform.rotateDegrees = -90;
        o.transform.rotateAxis = {1, 0, 0};
        c.camera.eye = {0, h, 0};
        c.camera.center = {0, 0, -4};
        c.summary = "a floor through the near plane, the eye " + text(h) + " above it";
    } else {
        c.camera.eye = {0, 0, 0};
        c.camera.center = {0, 0, -1};
        const bool tilted = r.chance(0.5);
        if (tilted) {
            o.transform.translate = {0, 0, -near};
            o.transform.rotateDegrees = r.grid(15, 75, 1);
            o.transform.rotateAxis = {1, 0, 0};
        } else {
            // Touching the near plane, 2^-10 of near in front of it: a quad exactly in it
            // (z_clip = -w_clip in exact arithmetic) lies on the clipping boundary, which
            // float32 rounding puts on either side, and the band does not model that.
            o.transform.translate = {0, 0, -near * (1 + 0x1.0p-10)};
        }
        c.summary = tilted ? "a quad tilted through the near plane"
                           : "a quad touching the near plane (2^-10 of near in front of it)";
    }
    c.camera.up = {0, 1, 0};
    c.camera.projection = Perspective{r.grid(30, 90, 1), near, 64};
    c.objects = {o};
}

void sliver(SceneRandom& r, Case& c) {
    Object& o = c.objects.front();
    const int kind = r.integer(0, 3);
    const int k = r.integer(6, 14);
    if (kind == 0) {
        o.shape = Quad{{2, std::ldexp(2.0, -k)}, Diagonal::bottomLeftToTopRight};
        c.summary = "a quad 2^" + std::to_string(k) + " times longer than wide";
    } else if (kind == 1) {
        o.shape = PlaneGrid{{2, 2}, 1 << std::min(k, 10), 1};
        c.summary = "a plane of 2^" + std::to_string(std::min(k, 10)) + " x 1 cells";
    } else if (kind == 2) {
        o.shape = Torus{1, std::ldexp(1.0, -k), r.integer(64, 256), 3};
        c.summary = "a torus with a tube 2^-" + std::to_string(k) + " of its radius";
    } else {
        o.shape = Sphere{1, r.integer(256, 1024), 3};
        c.summary = "a sphere of many slices and 3 stacks";
    }
}

// A quad or plane scaled by 0 along x or y, unrotated: each of its triangles has zero area,
// in exact arithmetic and in float32 (its vertices lie on one line), and its normals are 0;
// or one seen exactly edge-on. Beside the scene's own objects.
void degenerate(SceneRandom& r, Case& c, const std::vector<std::string>& files) {
    Object o = flatObject(r, files);
    o.transform.translate = {r.grid(-0.5, 0.5, 0.125), r.grid(-0.5, 0.5, 0.125), 0};
    if (r.chance(0.3)) {
        c.camera.eye = {r.grid(2, 6, 0.5), 0, 0};
        c.camera.center = {0, 0, 0};
        c.camera.up = {0, 1, 0};
        c.summary = "a quad seen exactly edge-on";
    } else {
        const bool alongX = r.chance(0.5);
        o.transform.scale = alongX ? Vec3d{0, 1, 1} : Vec3d{1, 0, 1};
        c.summary = std::string("a plane scaled by 0 along ") + (alongX ? "x" : "y");
    }
    c.objects.push_back(o);
}

// A positional light on a plane: at one of its vertices (distance 0 there) or inside it.
void lightOnSurface(SceneRandom& r, Case& c, const std::vector<std::string>& files) {
    lit(c);
    Object o = flatObject(r, files);
    double half = 1.0;
    int cells = 1;
    if (const auto* q = std::get_if<Quad>(&o.shape)) half = q->size.x / 2;
    if (auto* p = std::get_if<PlaneGrid>(&o.shape)) {
        half = p->size.x / 2;
        p->cellsY = p->cellsX;
        cells = p->cellsX;
    }
    const bool atVertex = r.chance(0.5);
    const double step = 2 * half / cells;
    const double x = atVertex ? -half + step * r.integer(0, cells) : r.grid(-half, half, half / 64);
    const double y = atVertex ? -half + step * r.integer(0, cells) : r.grid(-half, half, half / 64);
    Light& l = c.lights.front();
    l.space = LightSpace::world;
    l.position = {x, y, 0, 1};
    l.spotCutoff = 180;
    l.constantAttenuation = r.grid(0.25, 1, 1.0 / 16);
    // GL's attenuation, not the lecture's 1/d: at d = 0 that is undefined (n . VP / 0 with no
    // direction VP; the suite's shader divides by 0 too), and the reference gave NaN there
    // (stress seed 2 scenes 93 and 285; docs/stress.md, "Findings").
    c.render.diffuseFalloff = DiffuseFalloff::attenuation;
    c.objects = {o};
    c.camera = cameraAround(r, {0, 0, 0}, r.grid(3, 6, 0.25));
    c.camera.eye.z = std::abs(c.camera.eye.z) + 0.5;
    c.summary = std::string("a light on the plane, ") + (atVertex ? "at a vertex" : "inside it") +
                " (" + text(x) + ", " + text(y) + ", 0)";
}

void saturatingLights(SceneRandom& r, Case& c) {
    lit(c);
    c.lights.clear();
    for (int i = 0; i < kMaxLights; ++i) {
        Light l = randomLight(r, i);
        l.diffuse = color(r, 0.75, 4);
        l.specular = color(r, 0.75, 4);
        l.ambient = color(r, 0.25, 1);
        c.lights.push_back(l);
    }
    c.lightModel.ambient = color(r, 0.5, 2);
    for (Object& o : c.objects) o.material.diffuse = color(r, 0.5, 1);
    c.summary = "8 lights brighter than 1";
}

}  // namespace

const char* familyName(StressFamily f) {
    switch (f) {
        case StressFamily::ordinary:
            return "ordinary";
        case StressFamily::grazing:
            return "grazing";
        case StressFamily::tiny:
            return "tiny";
        case StressFamily::huge:
            return "huge";
        case StressFamily::shininess:
            return "shininess";
        case StressFamily::repeat:
            return "repeat";
        case StressFamily::nearPlane:
            return "near_plane";
        case StressFamily::sliver:
            return "sliver";
        case StressFamily::degenerate:
            return "degenerate";
        case StressFamily::lightOnSurface:
            return "light_on_surface";
        case StressFamily::saturatingLights:
            return "saturating_lights";
    }
    return "ordinary";
}

StressFamily stressFamily(std::size_t index) {
    const std::size_t k = index % (kStressFamilies + 1);
    return k >= kStressFamilies ? StressFamily::ordinary : static_cast<StressFamily>(k);
}

StressScene stressScene(std::uint64_t seed, std::size_t index,
                        const std::vector<std::string>& textureFiles) {
    SceneRandom r(seed, index);
    StressScene s;
    s.family = stressFamily(index);
    char number[8];
    std::snprintf(number, sizeof number, "%04zu", index % 10000);
    s.id = "s" + std::to_string(seed) + "_" + (index >= 10000 ? std::to_string(index) : number) +
           "_" + familyName(s.family);
    Case& c = s.c;
    c = ordinaryScene(r, textureFiles);
    c.summary = "random lights, materials and shapes";
    switch (s.family) {
        case StressFamily::ordinary:
            break;
        case StressFamily::grazing:
            grazing(r, c, textureFiles);
            break;
        case StressFamily::tiny:
            tiny(r, c);
            break;
        case StressFamily::huge:
            huge(r, c);
            break;
        case StressFamily::shininess:
            shininess(r, c);
            break;
        case StressFamily::repeat:
            repeat(r, c, textureFiles);
            break;
        case StressFamily::nearPlane:
            nearPlane(r, c, textureFiles);
            break;
        case StressFamily::sliver:
            sliver(r, c);
            break;
        case StressFamily::degenerate:
            degenerate(r, c, textureFiles);
            break;
        case StressFamily::lightOnSurface:
            lightOnSurface(r, c, textureFiles);
            break;
        case StressFamily::saturatingLights:
            saturatingLights(r, c);
            break;
    }
    c.id = s.id;
    c.summary = "stress seed " + std::to_string(seed) + " scene " + std::to_string(index) + " (" +
                familyName(s.family) + "): " + c.summary;
    return s;
}

}  // namespace shadecheck
