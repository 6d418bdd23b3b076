// The Vulkan backend: fixed-function OpenGL 2.1 lighting and texturing in GLSL 450 shaders on
// a Vulkan device, rendered offscreen and read back (README.md has the conventions).
#pragma once

#include <memory>
#include <string>

#include "../backend.h"
#include "result.h"
#include "vulkan_device.h"  // vulkanBackendNames

namespace shadecheck {

// "vk-lavapipe" (the device whose name contains "llvmpipe") or "vk-<device>" as
// vulkanBackendNames gives it. An Error, with the reason, when no such device can start.
Result<std::unique_ptr<Backend>> createVulkanBackend(const std::string& name);

}  // namespace shadecheck
