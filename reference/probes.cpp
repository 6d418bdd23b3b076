#include "probes.h"

#include <array>
#include <cmath>
#include <random>

namespace shadecheck {
namespace {

Case baseCase(const std::string& id, const std::string& what) {
    Case c;
    c.id = "probe." + id;
    c.path = "(probe, built in code)";
    c.summary = what;
    c.width = 64;
    c.height = 64;
    c.background = {0.0, 0.0, 0.0, 0.0};
    c.camera.projection = Orthographic{};  // [-1, 1]^3, identity view
    return c;
}

// A textured quad that covers the whole viewport: size x size, rotated about z, its texture
// coordinates scaled and offset; lighting off and REPLACE, so the color is the sample.
Probe filterProbe(const std::string& id, TextureFilter filter, TexelImage texels, double size,
                  double degrees, double scale, Vec2d offset, const std::string& what) {
    Probe p{id,
            filter == TextureFilter::linear ? ProbeKind::filterLinear : ProbeKind::filterNearest,
            what, baseCase(id, what)};
    Object quad;
    quad.shape = Quad{{size, size}, Diagonal::bottomLeftToTopRight};
    quad.transform.rotateDegrees = degrees;
    quad.texcoordScale = {scale, scale};
    quad.texcoordOffset = offset;
    Texture tex;
    tex.width = texels.width;
    tex.height = texels.height;
    tex.format = TexelFormat::rgba;
    tex.minFilter = tex.magFilter = filter;
    tex.envMode = TextureEnvMode::replace;
    tex.image = std::move(texels);
    quad.texture = tex;
    p.c.objects.push_back(quad);
    return p;
}

TexelImage constantTexels(int width, int height, std::array<std::uint8_t, 4> texel) {
    TexelImage image{width, height, TexelFormat::rgba, {}};
    for (int i = 0; i < width * height; ++i)
        image.texels.insert(image.texels.end(), texel.begin(), texel.end());
    return image;
}

// Two strips two pixels wide per step k = 1 .. kMaxSubpixelStep, in window coordinates (the
// camera is [0, 64]^2): the near edge at column + 1/2 - 2^-k (the center is inside) and at
// column + 1/2 + 2^-k (outside); each reaches past the far border. Vertical edges (left
// edges, strips stacked by rows) measure x; horizontal ones (bottom edges, strips side by
// side) measure y. Every coordinate is exact in float32.
Probe subpixelProbe(bool horizontalEdges) {
    const std::string id = horizontalEdges ? "subpixel.rows" : "subpixel.edges";
    const std::string what =
        std::string(horizontalEdges ? "horizontal edges 2^-k pixel below and above"
                                    : "vertical edges 2^-k pixel left and right of") +
        " a pixel center, k = 1.." + std::to_string(kMaxSubpixelStep) +
        "; the finest k whose coverage follows";
    Probe p{id, ProbeKind::subpixel, what, baseCase(id, what), horizontalEdges};
    p.c.camera.projection = Orthographic{0.0, 64.0, 0.0, 64.0, -1.0, 1.0};
    for (int k = 1; k <= kMaxSubpixelStep; ++k)
        for (int side = 0; side < 2; ++side) {
            const double step = std::ldexp(1.0, -k);
            const double nearEdge = kSubpixelColumn + 0.5 + (side == 0 ? -step : step);
            const double farEdge = 80.0;
            const double across = 2.0 * (2 * (k - 1) + side);  // the strip's first pixel
            const double along = (nearEdge + farEdge) / 2.0, length = farEdge - nearEdge;
            Object strip;
            strip.shape = horizontalEdges ? Quad{{2.0, length}, Diagonal::bottomLeftToTopRight}
                                          : Quad{{length, 2.0}, Diagonal::bottomLeftToTopRight};
            strip.transform.translate =
                horizontalEdges ? Vec3d{across + 1.0, along, 0.0} : Vec3d{along, across + 1.0, 0.0};
            p.c.objects.push_back(strip);
        }
    return p;
}

// A quad tilted out of the screen (or not), with the depth test on, inside near and far.
Probe depthProbe(const std::string& id, double degrees, const std::string& what) {
    Probe p{id, ProbeKind::depth, what, baseCase(id, what)};
    p.c.camera.projection = Orthographic{-1.0, 1.0, -1.0, 1.0, -4.0, 4.0};
    p.c.render.depthTest = true;
    Object quad;
    quad.shape = Quad{{4.0, 4.0}, Diagonal::bottomLeftToTopRight};
    quad.transform.translate = {0.0, 0.0, -0.5};
    quad.transform.rotateDegrees = degrees;
    quad.transform.rotateAxis = {1.0, 0.6, 0.0};
    p.c.objects.push_back(quad);
    return p;
}

// A lit sphere, flat (per-vertex lighting, the provoking vertex's color over each triangle)
// or Phong (per pixel): a directional light with specular and a positional spotlight with
// attenuation, parameters from `seed`.
Probe lightingProbe(const std::string& id, ShadeModel model, unsigned seed,
                    const std::string& what) {
    Probe p{id, ProbeKind::lighting, what, baseCase(id, what)};
    std::mt19937 random(seed);
    auto uniform = [&](double lo, double hi) {
        return lo + (hi - lo) * (static_cast<double>(random()) / 4294967296.0);
    };
    p.c.render.lighting = true;
    p.c.render.depthTest = true;
    p.c.render.shadeModel = model;
    p.c.camera.projection = Orthographic{-1.0, 1.0, -1.0, 1.0, -2.0, 2.0};
    p.c.lightModel.ambient = {uniform(0, 0.2), uniform(0, 0.2), uniform(0, 0.2), 1.0};
    Light sun = Light::defaults(0);
    sun.position = {uniform(-1, 1), uniform(-1, 1), 1.0, 0.0};
    sun.diffuse = {uniform(0.3, 0.8), uniform(0.3, 0.8), uniform(0.3, 0.8), 1.0};
    sun.specular = {uniform(0.3, 1), uniform(0.3, 1), uniform(0.3, 1), 1.0};
    Light spot = Light::defaults(1);
    spot.position = {uniform(-0.5, 0.5), uniform(-0.5, 0.5), 1.5, 1.0};
    spot.diffuse = {uniform(0.2, 0.6), uniform(0.2, 0.6), uniform(0.2, 0.6), 1.0};
    spot.specular = {uniform(0.2, 0.6), uniform(0.2, 0.6), uniform(0.2, 0.6), 1.0};
    spot.spotDirection = {0.0, 0.0, -1.0};
    spot.spotCutoff = 60.0;
    spot.spotExponent = uniform(1, 8);
    spot.constantAttenuation = 1.0;
    spot.linearAttenuation = uniform(0, 0.3);
    spot.quadraticAttenuation = uniform(0, 0.2);
    p.c.lights = {sun, spot};
    Object ball;
    ball.shape = Sphere{0.8, 16, 8};
    ball.material.ambient = {uniform(0, 1), uniform(0, 1), uniform(0, 1), 1.0};
    ball.material.diffuse = {uniform(0.3, 1), uniform(0.3, 1), uniform(0.3, 1), 1.0};
    ball.material.specular = {uniform(0.2, 0.8), uniform(0.2, 0.8), uniform(0.2, 0.8), 1.0};
    ball.material.shininess = uniform(5, 60);
    p.c.objects.push_back(ball);
    return p;
}

}  // namespace

const char* probeKindName(ProbeKind kind) {
    switch (kind) {
        case ProbeKind::filterLinear:
            return "filter-linear";
        case ProbeKind::filterNearest:
            return "filter-nearest";
        case ProbeKind::subpixel:
            return "subpixel";
        case ProbeKind::depth:
            return "depth";
        case ProbeKind::lighting:
            return "lighting";
    }
    return "?";
}

TexelImage randomTexels(int width, int height, unsigned seed) {
    std::mt19937 random(seed);
    TexelImage image{width, height, TexelFormat::rgba, {}};
    image.texels.resize(static_cast<std::size_t>(width) * height * 4);
    for (std::uint8_t& b : image.texels) b = static_cast<std::uint8_t>(random() >> 24);
    return image;
}

std::vector<Probe> probeCatalogue() {
    const auto linear = TextureFilter::linear, nearest = TextureFilter::nearest;
    return {
        filterProbe("filter.linear.aligned", linear, randomTexels(8, 8, 1), 2.0, 0.0, 1.0, {0, 0},
                    "LINEAR, 8x8 random texels over 64x64 pixels, axis-aligned: weights k/16"),
        filterProbe("filter.linear.rotated", linear, randomTexels(8, 8, 2), 3.0, 17.0, 0.37,
                    {0.3, 0.1}, "LINEAR, 8x8 random texels, rotated 17 degrees, scale 0.37"),
        filterProbe("filter.linear.repeat", linear, randomTexels(8, 8, 3), 3.0, 30.0, 3.3,
                    {-0.7, 0.2}, "LINEAR, 8x8 random texels, rotated 30 degrees, scale 3.3"),
        filterProbe("filter.linear.64", linear, randomTexels(64, 64, 4), 3.0, 11.0, 0.4,
                    {0.05, 0.6}, "LINEAR, 64x64 random texels, rotated 11 degrees, scale 0.4"),
        filterProbe("filter.linear.constant", linear, constantTexels(8, 8, {128, 128, 230, 255}),
                    3.0, 30.0, 3.3, {0.0, 0.0},
                    "LINEAR, every texel (128, 128, 230, 255): any weights give c/255"),
        filterProbe("filter.nearest.aligned", nearest, randomTexels(8, 8, 5), 2.0, 0.0, 1.0, {0, 0},
                    "NEAREST, 8x8 random texels, axis-aligned"),
        filterProbe("filter.nearest.rotated", nearest, randomTexels(8, 8, 6), 3.0, 17.0, 0.37,
                    {0.3, 0.1}, "NEAREST, 8x8 random texels, rotated 17 degrees, scale 0.37"),
        subpixelProbe(false),
        subpixelProbe(true),
        depthProbe("depth.plane", 35.0, "a plane tilted 35 degrees, depth read back as float"),
        depthProbe("depth.constant", 0.0, "a plane of constant window z 0.5625"),
        lightingProbe("lighting.vertex", ShadeModel::flat, 7,
                      "flat-shaded sphere: per-vertex lighting, directional and spot lights"),
        lightingProbe("lighting.pixel", ShadeModel::phong, 8,
                      "Phong-shaded sphere: per-pixel lighting, directional and spot lights"),
    };
}

}  // namespace shadecheck
