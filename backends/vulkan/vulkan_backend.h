// The Vulkan backend: fixed-function OpenGL 2.1 lighting and texturing in GLSL 450 shaders on
// a Vulkan device, rendered offscreen and read back (README.md has the conventions).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "../backend.h"
#include "result.h"

namespace shadecheck {

// "vk-lavapipe" (the device whose name contains "llvmpipe") or "vk-<device>" as
// vulkanBackendNames gives it. An Error, with the reason, when no such device can start.
Result<std::unique_ptr<Backend>> createVulkanBackend(const std::string& name);

// "vk-lavapipe" and "vk-<sanitized device name>" for every other physical device, enumerated
// once per process (in a short-lived child process, so that the caller never loads a Vulkan
// driver itself). Empty when no Vulkan instance or device can be created.
std::vector<std::string> vulkanBackendNames();

}  // namespace shadecheck
