// The OSMesa backend: one compatibility-profile context per backend object, reused for every
// case, with all the state a case controls set again before each draw.

// glext.h declares the post-1.1 entry points only with this defined (platform-notes.md), and
// it must come before the first GL header, whichever header includes it.
#define GL_GLEXT_PROTOTYPES
#include "osmesa_backend.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <utility>
#include <vector>

#include "fixed_function.h"
#include "float_target.h"
#include "glsl_path.h"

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

class OsmesaBackend final : public Backend {
  public:
    explicit OsmesaBackend(OSMesaContext context) : context_(context) {}
    ~OsmesaBackend() override { OSMesaDestroyContext(context_); }
    OsmesaBackend(const OsmesaBackend&) = delete;
    OsmesaBackend& operator=(const OsmesaBackend&) = delete;

    // Reads the renderer, version and precision, and checks that Mesa loaded `driver`.
    std::optional<Error> start(const std::string& driver);

    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case& c,
                                                 const std::string& path) const override {
        return glPathUnsupported(info_, c, path);
    }
    Result<Image> render(const Case& c, const SceneGeometry& geometry,
                         const std::string& path) override;
    Result<FloatReadback> renderFloat(const Case& c, const SceneGeometry& geometry,
                                      const std::string& path) override;

  private:
    std::optional<Error> bind(int width, int height);
    // What render and renderFloat share: the path and the case checked, then bound (`check`);
    // the case drawn on the path into what is bound (`draw`).
    std::optional<Error> check(const Case& c, const SceneGeometry& geometry,
                               const std::string& path);
    std::optional<Error> draw(const Case& c, const SceneGeometry& geometry,
                              const std::string& path);
    Error fail(const std::string& message) const { return Error{info_.name + ": " + message}; }

    OSMesaContext context_;
    BackendInfo info_;
    GlLimits limits_;                        // GL 2.1's minimums until start() queries them
    GlslPath glsl_;                          // its program lives as long as the context
    std::vector<std::uint8_t> framebuffer_;  // OSMesa's color buffer, row 0 at the bottom
    GlFloatTarget float_;                    // renderFloat's framebuffer object
};

// Makes the context current on a fresh width x height RGBA8 buffer.
std::optional<Error> OsmesaBackend::bind(int width, int height) {
    framebuffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
    if (!OSMesaMakeCurrent(context_, framebuffer_.data(), GL_UNSIGNED_BYTE, width, height))
        return fail("OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                    std::to_string(height) + " buffer");
    return std::nullopt;
}

std::optional<Error> OsmesaBackend::start(const std::string& driver) {
    info_.name = "gl-" + driver;
    info_.api = "opengl";
    info_.paths = {kFixedFunctionPath, kGlslPath};
    info_.driver = driver;
    if (auto error = bind(1, 1)) return error;

    info_.renderer = glString(GL_RENDERER);
    info_.version = glString(GL_VERSION);
    // Mesa picks the Gallium driver once per process: a second driver shows as the first.
    if (info_.renderer.find(driver) == std::string::npos)
        return fail("GL_RENDERER is \"" + info_.renderer + "\", not " + driver +
                    " (OSMesa loads one Gallium driver per process; run each GL backend in "
                    "its own process)");

    // The precision the driver advertises.
    info_.precision = queryFixedFunctionPrecision();
    stateReasons(driver, info_.precision.reasons);

    // The largest buffer a case may ask for.
    GLint viewportDims[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewportDims);
    GLint osmesaWidth = 0, osmesaHeight = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &osmesaWidth);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &osmesaHeight);
    limits_.maxWidth = std::min(viewportDims[0], osmesaWidth);
    limits_.maxHeight = std::min(viewportDims[1], osmesaHeight);
    limits_.maxTextureSize = queryMaxTextureSize();

    if (auto error = takeGlError()) return fail(*error + " while starting");
    return std::nullopt;
}

std::optional<Error> OsmesaBackend::check(const Case& c, const SceneGeometry& geometry,
                                          const std::string& path) {
    if (path != kFixedFunctionPath && path != kGlslPath)
        return Error{unknownPathReason(info_, path)};
    if (auto reason = fixedFunctionInvalid(c, geometry, limits_))
        return fail("case " + c.id + ": " + *reason);
    return bind(c.width, c.height);
}

std::optional<Error> OsmesaBackend::draw(const Case& c, const SceneGeometry& geometry,
                                         const std::string& path) {
    auto drawn = path == kGlslPath ? glsl_.draw(c, geometry) : drawFixedFunction(c, geometry);
    if (!drawn) return fail("case " + c.id + ": " + drawn.error().message);
    return std::nullopt;
}

Result<Image> OsmesaBackend::render(const Case& c, const SceneGeometry& geometry,
                                    const std::string& path) {
    if (auto error = check(c, geometry, path)) return *error;
    if (auto error = draw(c, geometry, path)) return *error;

    // OSMesa's row 0 is the bottom row (OSMESA_Y_UP); the Image's row 0 is the top.
    Image image(c.width, c.height);
    const std::size_t rowBytes = static_cast<std::size_t>(c.width) * 4;
    for (int y = 0; y < c.height; ++y)
        std::memcpy(image.pixel(0, y),
                    framebuffer_.data() + static_cast<std::size_t>(c.height - 1 - y) * rowBytes,
                    rowBytes);
    return image;
}

// The same draw into the float target, over OSMesa's buffer (which makes the context current).
Result<FloatReadback> OsmesaBackend::renderFloat(const Case& c, const SceneGeometry& geometry,
                                                 const std::string& path) {
    if (auto error = check(c, geometry, path)) return *error;
    if (auto error = float_.bind(c.width, c.height)) return fail("case " + c.id + ": " + *error);
    if (auto error = draw(c, geometry, path)) {
        GlFloatTarget::unbind();
        return *error;
    }
    Result<FloatReadback> image = float_.read(c.width, c.height);
    if (!image) return fail("case " + c.id + ": " + image.error().message);
    return image;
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
    if (auto error = backend->start(driver)) return *error;
    return std::unique_ptr<Backend>(std::move(backend));
}

}  // namespace shadecheck
