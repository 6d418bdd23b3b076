// What a backend says about itself: its names, its paths and the precision it advertises,
// which chooses the band that judges it. Plain data, no GPU API: the report writers read it.
#pragma once

#include <string>
#include <vector>

#include "precision.h"

namespace shadecheck {

struct BackendInfo {
    std::string name;      // gl-llvmpipe, vk-lavapipe, reference, ...
    std::string api;       // opengl, vulkan, reference
    std::string driver;    // llvmpipe, softpipe, zink, lavapipe, ...
    std::string renderer;  // GL_RENDERER or the device name
    std::string version;   // GL_VERSION or the driver version
    PrecisionProfile precision;
    // The ways it can draw a case, each a row of the results: "fixed-function" and "glsl"
    // for OpenGL, "glsl" for Vulkan, "cpu" for the reference and the analytic caster. The
    // first is the backend's own choice where a caller names none.
    std::vector<std::string> paths;

    bool operator==(const BackendInfo&) const = default;
};

// The path names backends use (BackendInfo::paths).
inline constexpr const char* kFixedFunctionPath = "fixed-function";
inline constexpr const char* kGlslPath = "glsl";
inline constexpr const char* kCpuPath = "cpu";

// The reason unsupportedReason gives, and the Error render gives, for a path `info` lacks.
inline std::string unknownPathReason(const BackendInfo& info, const std::string& path) {
    std::string known;
    for (const std::string& p : info.paths) known += (known.empty() ? "" : ", ") + p;
    return info.name + " has no path \"" + path + "\" (its paths: " + known + ")";
}

// Whether `info` lists `path`.
inline bool hasPath(const BackendInfo& info, const std::string& path) {
    for (const std::string& p : info.paths)
        if (p == path) return true;
    return false;
}

}  // namespace shadecheck
