// The uniform block of one draw, std140, as scene.glsl declares it for both GLSL paths (Vulkan
// and OpenGL): the camera's matrices, the object's materials, the lights in eye space
// (camera.h's eyeLight: the modelview current at glLightfv(GL_POSITION)) and the switches of
// the case's state.
#pragma once

#include <cstdint>

#include "case.h"
#include "lighting.h"

namespace shadecheck {

struct alignas(16) LightBlock {
    float position[4];
    float ambient[4];
    float diffuse[4];
    float specular[4];
    float spotDirection[4];  // w: cos(cutoff)
    float factors[4];        // spot exponent, constant, linear, quadratic attenuation
    std::int32_t flags[4];   // x: a spot light
};
static_assert(sizeof(LightBlock) == 7 * 16);

struct alignas(16) MaterialBlock {
    float ambient[4];
    float diffuse[4];
    float specular[4];
    float emission[4];
    float shininess[4];
};
static_assert(sizeof(MaterialBlock) == 5 * 16);

struct alignas(16) SceneBlock {
    float eyeFromWorld[16];  // column-major
    float clipFromEye[16];
    float normalFromWorld[16];
    float modelAmbient[4];
    MaterialBlock frontMaterial;
    MaterialBlock backMaterial;
    LightBlock lights[kMaxLights];
    std::int32_t mode0[4];  // light count, lighting, shade model (0 flat, 1 smooth, 2 phong),
                            // two-sided
    std::int32_t mode1[4];  // local viewer, separate specular, classic Phong, 1/d diffuse
    std::int32_t mode2[4];  // lecture spot factor, texture, REPLACE, RGB texture
    std::int32_t mode3[4];  // normal map, affine texcoords
};
static_assert(sizeof(SceneBlock) == 3 * 64 + 16 + 2 * 80 + kMaxLights * 112 + 4 * 16);

// The block for drawing `object` of `c` (at most kMaxLights lights: the caller checks).
SceneBlock sceneBlock(const Case& c, const Object& object);

}  // namespace shadecheck
