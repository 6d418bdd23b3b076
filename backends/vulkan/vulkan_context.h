// One Vulkan instance, physical device, logical device and queue, created once per backend
// and shared by every case it renders; with the validation layer and a debug messenger that
// records every message when SHADECHECK_VULKAN_VALIDATION=1.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "result.h"

namespace shadecheck {

// "vk-" and the device name in lower case, each run of other characters than letters and
// digits one '-': "vk-llvmpipe-llvm-15-0-6-256-bits".
std::string vulkanBackendNameOf(const std::string& deviceName);

// Whether SHADECHECK_VULKAN_VALIDATION is set to a value other than "" or "0".
bool vulkanValidationRequested();

// A VkResult as its VK_* name (or its number).
std::string vkResultName(VkResult result);

class VulkanContext {
  public:
    // The first physical device whose name contains `deviceNameContains` (or, when
    // `exactBackendName` is set, whose vulkanBackendNameOf equals it).
    struct Selector {
        std::string deviceNameContains;
        std::string exactBackendName;
    };
    static Result<std::unique_ptr<VulkanContext>> create(const Selector& selector);

    ~VulkanContext();
    VulkanContext(const VulkanContext&) = delete;
    VulkanContext& operator=(const VulkanContext&) = delete;

    VkDevice device() const { return device_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queueFamily() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceDriverProperties& driverProperties() const { return driver_; }
    // VK_EXT_provoking_vertex with provokingVertexLast is enabled on the device.
    bool provokingVertexLast() const { return provokingVertexLast_; }
    bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }

    // A memory type index among `typeBits` with all of `flags`.
    std::optional<std::uint32_t> memoryType(std::uint32_t typeBits,
                                            VkMemoryPropertyFlags flags) const;

    // The validation messages recorded since the last call.
    std::vector<std::string> takeValidationMessages();

  private:
    VulkanContext() = default;
    Result<void> start(const Selector& selector);
    static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(
        VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    std::uint32_t queueFamily_ = 0;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceDriverProperties driver_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    bool provokingVertexLast_ = false;
    std::vector<std::string> messages_;
};

// The names of every physical device, by a short-lived instance; an Error with the reason
// when no instance can be created.
Result<std::vector<std::string>> enumerateVulkanDeviceNames();

}  // namespace shadecheck
