#include "analytic_backend.h"
#include "backend.h"
#include "egl_backend.h"
#include "osmesa_backend.h"
#include "reference_backend.h"

namespace shadecheck {

std::vector<std::string> knownBackendNames() {
    return {"reference", "analytic", "gl-llvmpipe", "gl-softpipe", "gl-zink"};
}

Result<std::unique_ptr<Backend>> createBackend(const std::string& name) {
    if (name == "reference") return createReferenceBackend();
    if (name == "analytic") return createAnalyticBackend();
    if (name == "gl-llvmpipe") return createOsmesaBackend("llvmpipe");
    if (name == "gl-softpipe") return createOsmesaBackend("softpipe");
    if (name == "gl-zink") return createEglZinkBackend();
    std::string known;
    for (const std::string& n : knownBackendNames()) known += (known.empty() ? "" : ", ") + n;
    return Error{"unknown backend '" + name + "' (known: " + known + ")"};
}

}  // namespace shadecheck
