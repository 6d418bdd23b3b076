#include "bench_scenes.h"

#include "texels.h"

namespace shadecheck {

Case lectureTorus(int n1, int n2, int width, int height) {
    Case c;
    c.id = "bench.torus_" + std::to_string(n1) + "x" + std::to_string(n2);
    c.summary = "The lecture's torus, R1 / R2 = 1 / 0.35, Gouraud";
    c.width = width;
    c.height = height;
    c.camera.projection = Perspective{40.0, 1.0, 20.0};
    c.camera.eye = {0.0, 3.0, 4.0};
    c.camera.center = {0.0, 0.0, 0.0};
    c.render.lighting = true;
    c.render.depthTest = true;
    Light light = Light::defaults(0);
    light.space = LightSpace::world;
    light.position = {2.0, 3.0, 2.0, 1.0};
    c.lights.push_back(light);
    Object torus;
    torus.shape = Torus{1.0, 0.35, n1, n2};
    // Whole bytes and powers of two over 255 keep products off rounding ties.
    torus.material.diffuse = {0.8, 0.5, 0.3, 1.0};
    torus.material.specular = {0.5, 0.5, 0.5, 1.0};
    torus.material.shininess = 20.0;
    c.objects.push_back(torus);
    return c;
}

namespace {

// A checker of whole-byte colors, n x m squares on w x h texels.
Texture checker(int w, int h, int n, int m, Vec4d color0, Vec4d color1) {
    Texture t;
    t.source = CheckerImage{n, m, color0, color1};
    t.width = w;
    t.height = h;
    t.image = generateTexels(t);
    return t;
}

}  // namespace

std::vector<FeatureStep> featureLadder(int n1, int n2, int width, int height) {
    std::vector<FeatureStep> steps;
    Case c = lectureTorus(n1, n2, width, height);
    // Ambient and diffuse only: no specular reflection.
    c.objects[0].material.specular = {0.0, 0.0, 0.0, 1.0};
    c.objects[0].material.shininess = 0.0;
    c.lights[0].specular = {0.0, 0.0, 0.0, 1.0};
    steps.push_back({"ambient + diffuse", c});
    c.objects[0].material.specular = {0.5, 0.5, 0.5, 1.0};
    c.objects[0].material.shininess = 20.0;
    c.lights[0].specular = {1.0, 1.0, 1.0, 1.0};
    steps.push_back({"+ specular", c});
    // A spotlight at the light's place, aimed at the torus's center, wide enough to light
    // most of it.
    c.lights[0].spotDirection = {-2.0, -3.0, -2.0};
    c.lights[0].spotCutoff = 40.0;
    c.lights[0].spotExponent = 2.0;
    steps.push_back({"+ spot", c});
    c.lights[0].constantAttenuation = 0.5;
    c.lights[0].linearAttenuation = 0.125;
    c.lights[0].quadraticAttenuation = 0.03125;
    steps.push_back({"+ attenuation", c});
    // 255, 230, 153 and 77, 102, 230 (cases/texture/modulate_lit_torus.toml's colors).
    c.objects[0].texture = checker(64, 16, 16, 4, {1.0, 230.0 / 255, 153.0 / 255, 1.0},
                                   {77.0 / 255, 102.0 / 255, 230.0 / 255, 1.0});
    steps.push_back({"+ texture", c});
    c.render.shadeModel = ShadeModel::phong;
    steps.push_back({"+ Phong shading", c});
    // Tangent-space normals tilted by (+-0.2, +-0.2) from +z, blue 230 / 255.
    c.objects[0].normalMap =
        checker(16, 16, 4, 4, {0.4, 0.4, 230.0 / 255, 1.0}, {0.6, 0.6, 230.0 / 255, 1.0});
    steps.push_back({"+ normal map", c});
    return steps;
}

}  // namespace shadecheck
