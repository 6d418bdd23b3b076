// The description, limits and names of Vulkan devices (vulkan_device.h).
#include "vulkan_device.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <limits>

namespace shadecheck {
namespace {

std::string versionString(std::uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
           "." + std::to_string(VK_API_VERSION_PATCH(v));
}

std::string describeVersion(const VulkanContext& context) {
    const VkPhysicalDeviceProperties& p = context.properties();
    const VkPhysicalDeviceDriverProperties& d = context.driverProperties();
    std::string s;
    if (d.driverInfo[0] != '\0') s += std::string(d.driverName) + " " + d.driverInfo + ", ";
    s += "driver version " + versionString(p.driverVersion) + ", Vulkan " +
         versionString(p.apiVersion);
    const VkConformanceVersion& c = d.conformanceVersion;
    if (c.major != 0)
        s += ", conformance " + std::to_string(c.major) + "." + std::to_string(c.minor) + "." +
             std::to_string(c.subminor) + "." + std::to_string(c.patch);
    return s;
}

PrecisionProfile precisionOf(const VulkanContext& context) {
    const VkPhysicalDeviceLimits& limits = context.properties().limits;
    PrecisionProfile p;
    p.subpixelBits = static_cast<int>(limits.subPixelPrecisionBits);
    p.subtexelBits = static_cast<int>(limits.subTexelPrecisionBits);
    p.filteredValueBits = 8;
    p.colorBits = 8;
    p.relativeError = 1e-5;
    p.provokingVertex = context.provokingVertexLast() ? PrecisionProfile::ProvokingVertex::last
                                                      : PrecisionProfile::ProvokingVertex::first;
    p.reasons.subpixel = "VkPhysicalDeviceLimits::subPixelPrecisionBits";
    p.reasons.subtexel =
        "VkPhysicalDeviceLimits::subTexelPrecisionBits (\"the number of fraction bits "
        "retained\" by frac in the Unnormalized Texel Coordinate Operations)";
    p.reasons.filteredValue = filteredValueReason(p.filteredValueBits);
    p.reasons.color = "the R8G8B8A8_UNORM color attachment";
    p.reasons.relativeError = relativeErrorReason();
    p.reasons.provokingVertex =
        context.provokingVertexLast()
            ? "GL's last: VK_EXT_provoking_vertex with VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT"
            : "Vulkan's first: the device lacks VK_EXT_provoking_vertex's provokingVertexLast";
    return p;
}

// The device names, one a line, from a child process: the caller stays free of any Vulkan
// driver (the harness forks its workers from it). In-process where fork fails.
std::vector<std::string> deviceNamesFromChild() {
    auto inProcess = [] {
        Result<std::vector<std::string>> names = enumerateVulkanDeviceNames();
        return names ? *names : std::vector<std::string>{};
    };
    int fds[2];
    if (pipe(fds) != 0) return inProcess();
    const pid_t pid = fork();
    if (pid < 0) {
        close(fds[0]);
        close(fds[1]);
        return inProcess();
    }
    if (pid == 0) {
        close(fds[0]);
        std::string text;
        for (const std::string& n : inProcess()) text += n + "\n";
        std::size_t done = 0;
        while (done < text.size()) {
            const ssize_t w = write(fds[1], text.data() + done, text.size() - done);
            if (w <= 0) break;
            done += static_cast<std::size_t>(w);
        }
        close(fds[1]);
        _exit(0);
    }
    close(fds[1]);
    std::string text;
    char buffer[512];
    for (;;) {
        const ssize_t r = read(fds[0], buffer, sizeof buffer);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        text.append(buffer, static_cast<std::size_t>(r));
    }
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) continue;
    std::vector<std::string> names;
    std::size_t start = 0;
    for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
        names.push_back(text.substr(start, end - start));
    return names;
}

}  // namespace

BackendInfo describeVulkanDevice(const VulkanContext& context, const std::string& name) {
    const VkPhysicalDeviceProperties& p = context.properties();
    BackendInfo info;
    info.name = name;
    info.api = "vulkan";
    info.paths = {kGlslPath};
    info.driver = name == kLavapipeBackendName ? "lavapipe" : context.driverProperties().driverName;
    if (info.driver.empty()) info.driver = p.deviceName;
    info.renderer = p.deviceName;
    info.version = describeVersion(context);
    info.precision = precisionOf(context);
    return info;
}

DrawLimits vulkanDrawLimits(const VulkanContext& context) {
    const VkPhysicalDeviceLimits& limits = context.properties().limits;
    const auto toInt = [](std::uint32_t v) {
        return static_cast<int>(std::min<std::uint32_t>(v, std::numeric_limits<int>::max()));
    };
    DrawLimits d;
    d.maxWidth = toInt(std::min(limits.maxImageDimension2D, limits.maxViewportDimensions[0]));
    d.maxHeight = toInt(std::min(limits.maxImageDimension2D, limits.maxViewportDimensions[1]));
    d.maxTextureSize = toInt(limits.maxImageDimension2D);
    d.textureSizeName = "maxImageDimension2D";
    d.lightsName = "the shaders'";
    d.maxVertices = std::numeric_limits<std::uint32_t>::max();
    d.drawCallName = "vkCmdDraw";
    return d;
}

std::vector<std::string> vulkanBackendNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        const std::vector<std::string> devices = deviceNamesFromChild();
        if (devices.empty()) return out;
        out.push_back(kLavapipeBackendName);
        for (const std::string& d : devices) {
            if (d.find("llvmpipe") != std::string::npos) continue;
            const std::string n = vulkanBackendNameOf(d);
            if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
        }
        return out;
    }();
    return names;
}

}  // namespace shadecheck
