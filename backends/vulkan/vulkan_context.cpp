#include "vulkan_context.h"

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace shadecheck {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool hasLayer(const char* name) {
    std::uint32_t count = 0;
    if (vkEnumerateInstanceLayerProperties(&count, nullptr) != VK_SUCCESS) return false;
    std::vector<VkLayerProperties> layers(count);
    if (vkEnumerateInstanceLayerProperties(&count, layers.data()) != VK_SUCCESS) return false;
    for (const VkLayerProperties& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

bool hasDeviceExtension(VkPhysicalDevice device, const char* name) {
    std::uint32_t count = 0;
    if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr) != VK_SUCCESS)
        return false;
    std::vector<VkExtensionProperties> extensions(count);
    if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()) !=
        VK_SUCCESS)
        return false;
    for (const VkExtensionProperties& e : extensions)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

// An instance for Vulkan 1.1 or later (negative viewport heights, vkGetPhysicalDevice*2),
// with the validation layer and VK_EXT_debug_utils when `validation`.
Result<VkInstance> createInstance(bool validation) {
    std::uint32_t version = VK_API_VERSION_1_0;
    if (vkEnumerateInstanceVersion(&version) != VK_SUCCESS || version < VK_API_VERSION_1_1)
        return Error{"the Vulkan loader offers version " +
                     std::to_string(VK_VERSION_MAJOR(version)) + "." +
                     std::to_string(VK_VERSION_MINOR(version)) + ", not 1.1"};
    VkApplicationInfo app{};
    app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    app.pApplicationName = "shadecheck";
    app.pEngineName = "shadecheck";
    app.apiVersion = VK_API_VERSION_1_2;

    std::vector<const char*> layers, extensions;
    if (validation) {
        if (!hasLayer(kValidationLayer))
            return Error{std::string("SHADECHECK_VULKAN_VALIDATION is set but ") +
                         kValidationLayer + " is not installed (vulkan-validationlayers)"};
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    VkInstanceCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkInstance instance = VK_NULL_HANDLE;
    if (VkResult r = vkCreateInstance(&info, nullptr, &instance); r != VK_SUCCESS)
        return Error{"vkCreateInstance failed: " + vkResultName(r)};
    return instance;
}

Result<std::vector<VkPhysicalDevice>> physicalDevices(VkInstance instance) {
    std::uint32_t count = 0;
    if (VkResult r = vkEnumeratePhysicalDevices(instance, &count, nullptr); r != VK_SUCCESS)
        return Error{"vkEnumeratePhysicalDevices failed: " + vkResultName(r)};
    std::vector<VkPhysicalDevice> devices(count);
    if (VkResult r = vkEnumeratePhysicalDevices(instance, &count, devices.data());
        r != VK_SUCCESS && r != VK_INCOMPLETE)
        return Error{"vkEnumeratePhysicalDevices failed: " + vkResultName(r)};
    devices.resize(count);
    if (devices.empty()) return Error{"no Vulkan physical device"};
    return devices;
}

}  // namespace

std::string vulkanBackendNameOf(const std::string& deviceName) {
    std::string out = "vk-";
    bool dash = false;
    for (char ch : deviceName) {
        const auto u = static_cast<unsigned char>(ch);
        if (std::isalnum(u)) {
            if (dash && out.size() > 3) out += '-';
            out += static_cast<char>(std::tolower(u));
            dash = false;
        } else {
            dash = true;
        }
    }
    return out;
}

bool vulkanValidationRequested() {
    const char* v = std::getenv("SHADECHECK_VULKAN_VALIDATION");
    return v && *v && std::strcmp(v, "0") != 0;
}

std::string vkResultName(VkResult result) {
    switch (result) {
        case VK_SUCCESS:
            return "VK_SUCCESS";
        case VK_NOT_READY:
            return "VK_NOT_READY";
        case VK_TIMEOUT:
            return "VK_TIMEOUT";
        case VK_INCOMPLETE:
            return "VK_INCOMPLETE";
        case VK_ERROR_OUT_OF_HOST_MEMORY:
            return "VK_ERROR_OUT_OF_HOST_MEMORY";
        case VK_ERROR_OUT_OF_DEVICE_MEMORY:
            return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
        case VK_ERROR_INITIALIZATION_FAILED:
            return "VK_ERROR_INITIALIZATION_FAILED";
        case VK_ERROR_DEVICE_LOST:
            return "VK_ERROR_DEVICE_LOST";
        case VK_ERROR_LAYER_NOT_PRESENT:
            return "VK_ERROR_LAYER_NOT_PRESENT";
        case VK_ERROR_EXTENSION_NOT_PRESENT:
            return "VK_ERROR_EXTENSION_NOT_PRESENT";
        case VK_ERROR_FEATURE_NOT_PRESENT:
            return "VK_ERROR_FEATURE_NOT_PRESENT";
        case VK_ERROR_INCOMPATIBLE_DRIVER:
            return "VK_ERROR_INCOMPATIBLE_DRIVER";
        case VK_ERROR_FORMAT_NOT_SUPPORTED:
            return "VK_ERROR_FORMAT_NOT_SUPPORTED";
        default:
            return "VkResult " + std::to_string(static_cast<int>(result));
    }
}

Result<std::unique_ptr<VulkanContext>> VulkanContext::create(const Selector& selector) {
    std::unique_ptr<VulkanContext> context(new VulkanContext());
    if (Result<void> started = context->start(selector); !started) return started.error();
    return context;
}

VKAPI_ATTR VkBool32 VKAPI_CALL VulkanContext::onMessage(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<VulkanContext*>(user);
    std::string level =
        (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
    self->messages_.push_back("validation " + level + ": " +
                              (data && data->pMessage ? data->pMessage : "(no message)"));
    return VK_FALSE;
}

Result<void> VulkanContext::start(const Selector& selector) {
    const bool validation = vulkanValidationRequested();
    Result<VkInstance> instance = createInstance(validation);
    if (!instance) return instance.error();
    instance_ = *instance;

    if (validation) {
        VkDebugUtilsMessengerCreateInfoEXT info{};
        info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
        info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
        info.pfnUserCallback = &VulkanContext::onMessage;
        info.pUserData = this;
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) return Error{"vkCreateDebugUtilsMessengerEXT is not available"};
        if (VkResult r = create(instance_, &info, nullptr, &messenger_); r != VK_SUCCESS)
            return Error{"vkCreateDebugUtilsMessengerEXT failed: " + vkResultName(r)};
    }

    Result<std::vector<VkPhysicalDevice>> devices = physicalDevices(instance_);
    if (!devices) return devices.error();
    std::string seen;
    for (VkPhysicalDevice d : *devices) {
        VkPhysicalDeviceProperties p{};
        vkGetPhysicalDeviceProperties(d, &p);
        const std::string name = p.deviceName;
        seen += (seen.empty() ? "" : ", ") + name;
        const bool match = selector.exactBackendName.empty()
                               ? name.find(selector.deviceNameContains) != std::string::npos
                               : vulkanBackendNameOf(name) == selector.exactBackendName;
        if (match) {
            physical_ = d;
            properties_ = p;
            break;
        }
    }
    if (physical_ == VK_NULL_HANDLE)
        return Error{"no Vulkan device matches " +
                     (selector.exactBackendName.empty() ? "\"" + selector.deviceNameContains + "\""
                                                        : selector.exactBackendName) +
                     " (devices: " + seen + ")"};
    if (properties_.apiVersion < VK_API_VERSION_1_1)
        return Error{std::string(properties_.deviceName) + " supports only Vulkan 1.0"};

    driver_.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
    if (properties_.apiVersion >= VK_API_VERSION_1_2) {
        VkPhysicalDeviceProperties2 p2{};
        p2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
        p2.pNext = &driver_;
        vkGetPhysicalDeviceProperties2(physical_, &p2);
    }
    driver_.pNext = nullptr;
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

    // A queue family with graphics.
    std::uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, families.data());
    bool found = false;
    for (std::uint32_t i = 0; i < familyCount && !found; ++i)
        if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) queueFamily_ = i, found = true;
    if (!found) return Error{std::string(properties_.deviceName) + " has no graphics queue"};

    // GL's provoking vertex, the last, where the device offers it.
    VkPhysicalDeviceProvokingVertexFeaturesEXT provoking{};
    provoking.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROVOKING_VERTEX_FEATURES_EXT;
    std::vector<const char*> extensions;
    if (hasDeviceExtension(physical_, VK_EXT_PROVOKING_VERTEX_EXTENSION_NAME)) {
        VkPhysicalDeviceFeatures2 features{};
        features.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
        features.pNext = &provoking;
        vkGetPhysicalDeviceFeatures2(physical_, &features);
        provokingVertexLast_ = provoking.provokingVertexLast == VK_TRUE;
        provoking.pNext = nullptr;
        provoking.transformFeedbackPreservesProvokingVertex = VK_FALSE;
        if (provokingVertexLast_) extensions.push_back(VK_EXT_PROVOKING_VERTEX_EXTENSION_NAME);
    }

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{};
    queueInfo.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    info.pNext = provokingVertexLast_ ? &provoking : nullptr;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    if (VkResult r = vkCreateDevice(physical_, &info, nullptr, &device_); r != VK_SUCCESS)
        return Error{"vkCreateDevice failed: " + vkResultName(r)};
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
    return {};
}

VulkanContext::~VulkanContext() {
    if (device_ != VK_NULL_HANDLE) {
        vkDeviceWaitIdle(device_);
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_ != VK_NULL_HANDLE) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

std::optional<std::uint32_t> VulkanContext::memoryType(std::uint32_t typeBits,
                                                       VkMemoryPropertyFlags flags) const {
    for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & flags) == flags)
            return i;
    return std::nullopt;
}

std::vector<std::string> VulkanContext::takeValidationMessages() {
    return std::exchange(messages_, {});
}

Result<std::vector<std::string>> enumerateVulkanDeviceNames() {
    Result<VkInstance> instance = createInstance(false);
    if (!instance) return instance.error();
    Result<std::vector<VkPhysicalDevice>> devices = physicalDevices(*instance);
    std::vector<std::string> names;
    if (devices)
        for (VkPhysicalDevice d : *devices) {
            VkPhysicalDeviceProperties p{};
            vkGetPhysicalDeviceProperties(d, &p);
            names.emplace_back(p.deviceName);
        }
    vkDestroyInstance(*instance, nullptr);
    if (!devices) return devices.error();
    return names;
}

}  // namespace shadecheck
