// The OSMesa backend: one compatibility-profile context per backend object, reused for every
// case, made current on a client-memory buffer of the case's size; the rest is GlBackend's.

// glext.h declares the post-1.1 entry points only with this defined (platform-notes.md), and
// it must come before the first GL header, whichever header includes it.
#define GL_GLEXT_PROTOTYPES
#include "osmesa_backend.h"

#include <GL/osmesa.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "gl_backend.h"

namespace shadecheck {
namespace {

// The drivers OSMesa's Gallium frontend can load on this platform; any other GALLIUM_DRIVER
// value makes OSMesaCreateContextAttribs crash instead of returning NULL.
bool isKnownDriver(const std::string& driver) {
    return driver == "llvmpipe" || driver == "softpipe";
}

// Where the numbers of the profile the driver decides come from.
void stateReasons(const std::string& driver, PrecisionProfile::Reasons& r) {
    r.color = "GL_RED/GREEN/BLUE_BITS of the OSMESA_RGBA buffer";
    if (driver == "llvmpipe") {
        r.subpixel =
            "GL_SUBPIXEL_BITS as the driver reports it: llvmpipe's rasterizer snaps vertices to "
            "a fixed-point grid of 1/256 pixel (FIXED_ORDER 8, lp_rast.h)";
        r.subtexel =
            "GL has no query for it; llvmpipe's fast AoS sampling path weighs texels with 8 "
            "fraction bits (lp_bld_sample_aos.c), and the same path returns the filtered value "
            "rounded to 8 bits (shadecheck probe measures both)";
        return;
    }
    r.subpixel =
        "GL_SUBPIXEL_BITS as the driver reports it: softpipe reports the GL 2.1 minimum, 4, "
        "while its setup (sp_setup.c) walks edges in float32 without snapping, so it is at least "
        "as precise as it claims and the band takes the claim";
    r.subtexel =
        "GL has no query for it; softpipe filters with float32 weights (sp_tex_sample.c), so it "
        "is at least as precise as the 8 that llvmpipe and lavapipe are judged by";
}

class OsmesaBackend final : public GlBackend {
  public:
    explicit OsmesaBackend(OSMesaContext context) : context_(context) {}
    ~OsmesaBackend() override { OSMesaDestroyContext(context_); }
    OsmesaBackend(const OsmesaBackend&) = delete;
    OsmesaBackend& operator=(const OsmesaBackend&) = delete;

    // Reads the renderer, version and precision, and checks that Mesa loaded `driver`.
    Result<void> start(const std::string& driver);

  private:
    Result<void> makeCurrent(int width, int height) override;

    OSMesaContext context_;
    std::vector<std::uint8_t> framebuffer_;  // OSMesa's color buffer, row 0 at the bottom
};

// Makes the context current on a fresh width x height RGBA8 buffer.
Result<void> OsmesaBackend::makeCurrent(int width, int height) {
    framebuffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
    if (!OSMesaMakeCurrent(context_, framebuffer_.data(), GL_UNSIGNED_BYTE, width, height))
        return Error{"OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                     std::to_string(height) + " buffer"};
    return {};
}

Result<void> OsmesaBackend::start(const std::string& driver) {
    info_.name = "gl-" + driver;
    if (Result<void> current = makeCurrent(1, 1); !current) return current;
    GLint osmesaWidth = 0, osmesaHeight = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &osmesaWidth);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &osmesaHeight);
    // Mesa picks the Gallium driver once per process: a second driver shows as the first.
    if (Result<void> described = describeContext(
            driver,
            "OSMesa loads one Gallium driver per process; run each GL backend in its own process",
            osmesaWidth, osmesaHeight);
        !described)
        return described;
    stateReasons(driver, info_.precision.reasons);
    return {};
}

}  // namespace

Result<std::unique_ptr<Backend>> createOsmesaBackend(const std::string& driver) {
    // The name first: Mesa crashes on a GALLIUM_DRIVER it does not know.
    if (!isKnownDriver(driver))
        return Error{"OSMesa driver \"" + driver + "\" is not llvmpipe or softpipe"};
    if (setenv("GALLIUM_DRIVER", driver.c_str(), 1) != 0)
        return Error{"gl-" + driver + ": setenv(GALLIUM_DRIVER) failed"};

    // One RGBA context with a 24-bit depth buffer, compatibility profile for fixed function;
    // Mesa gives its highest compatibility version (llvmpipe 4.5, softpipe 3.3), which the
    // GLSL path's GLSL 3.30 needs.
    // clang-format off
    const int attributes[] = {
        OSMESA_FORMAT,                OSMESA_RGBA,
        OSMESA_DEPTH_BITS,            24,
        OSMESA_STENCIL_BITS,          0,
        OSMESA_ACCUM_BITS,            0,
        OSMESA_PROFILE,               OSMESA_COMPAT_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION, 2,
        OSMESA_CONTEXT_MINOR_VERSION, 1,
        0};
    // clang-format on
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context)
        return Error{"gl-" + driver + ": OSMesaCreateContextAttribs failed (GL 2.1 compatibility)"};

    auto backend = std::make_unique<OsmesaBackend>(context);  // owns the context from here
    if (Result<void> started = backend->start(driver); !started)
        return Error{"gl-" + driver + ": " + started.error().message};
    return std::unique_ptr<Backend>(std::move(backend));
}

}  // namespace shadecheck
