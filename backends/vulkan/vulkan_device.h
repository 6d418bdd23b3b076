// A Vulkan device as the suite sees it: its description (BackendInfo: names, versions, the
// precision its limits advertise), what it can draw (DrawLimits), and the backend names of
// the devices present.
#pragma once

#include <string>
#include <vector>

#include "backend_info.h"
#include "drawability.h"
#include "vulkan_context.h"

namespace shadecheck {

// The backend name of the device whose name contains "llvmpipe".
inline constexpr const char* kLavapipeBackendName = "vk-lavapipe";

// The backend `name` on `context`'s device: api "vulkan", the GLSL path, the driver, the
// device name as renderer, the driver and API versions, the precision from its limits.
BackendInfo describeVulkanDevice(const VulkanContext& context, const std::string& name);

// The largest image (maxImageDimension2D within maxViewportDimensions), texture
// (maxImageDimension2D) and vertex count (vkCmdDraw's uint32_t) of `context`'s device, and
// the shaders' kMaxLights.
DrawLimits vulkanDrawLimits(const VulkanContext& context);

// "vk-lavapipe" and "vk-<sanitized device name>" for every other physical device, enumerated
// once per process (in a short-lived child process, so that the caller never loads a Vulkan
// driver itself). Empty when no Vulkan instance or device can be created.
std::vector<std::string> vulkanBackendNames();

}  // namespace shadecheck
