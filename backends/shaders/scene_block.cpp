// The uniform block the shared GLSL reads (scene_block.h).
#include "scene_block.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <numbers>

#include "camera.h"

namespace shadecheck {
namespace {

void put(float (&out)[4], const Vec4d& v) {
    out[0] = static_cast<float>(v.x);
    out[1] = static_cast<float>(v.y);
    out[2] = static_cast<float>(v.z);
    out[3] = static_cast<float>(v.w);
}

// Column-major floats, as std140 lays out a mat4.
void put(float (&out)[16], const glm::mat4& m) {
    std::copy_n(glm::value_ptr(m), 16, out);
}

void put(MaterialBlock& out, const Material& m) {
    put(out.ambient, m.ambient);
    put(out.diffuse, m.diffuse);
    put(out.specular, m.specular);
    put(out.emission, m.emission);
    put(out.shininess, Vec4d{m.shininess, 0.0, 0.0, 0.0});
}

int shadeModelCode(ShadeModel s) {
    switch (s) {
        case ShadeModel::flat:
            return 0;
        case ShadeModel::smooth:
            return 1;
        case ShadeModel::phong:
            return 2;
    }
    return 1;
}

}  // namespace

SceneBlock sceneBlock(const Case& c, const Object& object) {
    SceneBlock b{};
    const CameraMatrices camera = cameraMatrices(c.camera, c.width, c.height);
    put(b.eyeFromWorld, glm::mat4(camera.eyeFromWorld));
    put(b.clipFromEye, glm::mat4(camera.clipFromEye));
    put(b.normalFromWorld, glm::mat4(glm::dmat4(normalMatrix(camera.eyeFromWorld))));
    put(b.modelAmbient, c.lightModel.ambient);
    put(b.frontMaterial, object.material);
    put(b.backMaterial, object.backMaterial ? *object.backMaterial : object.material);

    int count = 0;
    for (const Light& l : c.lights) {
        if (count == kMaxLights) break;
        LightBlock& out = b.lights[count++];
        const EyeLight e = eyeLight(l, camera.eyeFromWorld);
        put(out.position, e.position);
        put(out.ambient, l.ambient);
        put(out.diffuse, l.diffuse);
        put(out.specular, l.specular);
        const double cosCutoff = std::cos(l.spotCutoff * std::numbers::pi / 180.0);
        put(out.spotDirection,
            Vec4d{e.spotDirection.x, e.spotDirection.y, e.spotDirection.z, cosCutoff});
        put(out.factors, Vec4d{l.spotExponent, l.constantAttenuation, l.linearAttenuation,
                               l.quadraticAttenuation});
        out.flags[0] = l.spotCutoff != 180.0 ? 1 : 0;
    }

    const RenderState& r = c.render;
    b.mode0[0] = count;
    b.mode0[1] = r.lighting ? 1 : 0;
    b.mode0[2] = shadeModelCode(r.shadeModel);
    b.mode0[3] = c.lightModel.twoSide ? 1 : 0;
    b.mode1[0] = c.lightModel.localViewer ? 1 : 0;
    b.mode1[1] = c.lightModel.colorControl == ColorControl::separateSpecular ? 1 : 0;
    b.mode1[2] = r.specularModel == SpecularModel::phong ? 1 : 0;
    b.mode1[3] = r.diffuseFalloff == DiffuseFalloff::inverseDistance ? 1 : 0;
    b.mode2[0] = r.spotFactor == SpotFactor::lecture ? 1 : 0;
    // As the reference: a texture without texels is no texture (fragment.cpp).
    const bool textured = object.texture && !object.texture->image.texels.empty();
    b.mode2[1] = textured ? 1 : 0;
    b.mode2[2] = textured && object.texture->envMode == TextureEnvMode::replace ? 1 : 0;
    b.mode2[3] = textured && object.texture->format == TexelFormat::rgb ? 1 : 0;
    b.mode3[0] = object.normalMap && !object.normalMap->image.texels.empty() ? 1 : 0;
    b.mode3[1] = r.texcoordInterpolation == TexcoordInterpolation::affine ? 1 : 0;
    return b;
}

}  // namespace shadecheck
