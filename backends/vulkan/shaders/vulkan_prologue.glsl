// Vulkan's definitions of the macros the shared GLSL (backends/shaders) leaves to each API:
// the descriptor set and bindings vulkan_pipeline.cpp creates, explicit varying locations,
// and GL's clip-space depth [-w, w] mapped to Vulkan's [0, w].
#define SHADECHECK_SCENE_LAYOUT layout(std140, set = 0, binding = 0)
#define SHADECHECK_VARYING(n) layout(location = n)
#define SHADECHECK_SAMPLER(n) layout(set = 0, binding = n)
#define SHADECHECK_CLIP_DEPTH_ZERO_TO_ONE 1
