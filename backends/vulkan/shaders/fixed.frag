#version 450
#extension GL_GOOGLE_include_directive : require
// The fragment stage: the shared one (backends/shaders/fixed_fragment.glsl) under Vulkan's
// macros.
#include "vulkan_prologue.glsl"
#include "scene.glsl"
#include "fixed_fragment.glsl"
