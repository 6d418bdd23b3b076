#include <algorithm>

#include "analytic_backend.h"
#include "backend.h"
#include "egl_backend.h"
#include "osmesa_backend.h"
#include "reference_backend.h"
#include "vulkan_backend.h"

namespace shadecheck {

std::vector<std::string> knownBackendNames() {
    std::vector<std::string> names = {"reference", "analytic", "gl-llvmpipe", "gl-softpipe",
                                      "gl-zink"};
    // vk-lavapipe always (a machine without Vulkan reports it skipped, with the reason), and
    // every other Vulkan device present.
    names.push_back("vk-lavapipe");
    for (const std::string& n : vulkanBackendNames())
        if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    return names;
}

Result<std::unique_ptr<Backend>> createBackend(const std::string& name) {
    if (name == "reference") return createReferenceBackend();
    if (name == "analytic") return createAnalyticBackend();
    if (name == "gl-llvmpipe") return createOsmesaBackend("llvmpipe");
    if (name == "gl-softpipe") return createOsmesaBackend("softpipe");
    if (name == "gl-zink") return createEglZinkBackend();
    if (name.rfind("vk-", 0) == 0) return createVulkanBackend(name);
    std::string known;
    for (const std::string& n : knownBackendNames()) known += (known.empty() ? "" : ", ") + n;
    return Error{"unknown backend '" + name + "' (known: " + known + ")"};
}

}  // namespace shadecheck
