// The EGL backend: one surfaceless display, one compatibility-profile context and one
// framebuffer object per backend object, reused for every case; the FBO's renderbuffers are
// reallocated when a case's size differs from the last one's.

// glext.h declares the post-1.1 entry points (the framebuffer objects of GL 3.0) only with
// this defined, before the first GL header (platform-notes.md).
#define GL_GLEXT_PROTOTYPES
#include "egl_backend.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fixed_function.h"
#include "float_target.h"
#include "glsl_path.h"

namespace shadecheck {
namespace {

std::string eglErrorHex() {
    const EGLint error = eglGetError();
    std::string hex = "0x0000";
    const char* digits = "0123456789ABCDEF";
    for (int i = 0; i < 4; ++i) hex[5 - i] = digits[(error >> (4 * i)) & 0xF];
    return "EGL error " + hex;
}

bool hasExtension(const char* extensions, const std::string& name) {
    if (!extensions) return false;
    const std::string all = std::string(" ") + extensions + " ";
    return all.find(" " + name + " ") != std::string::npos;
}

// Where the numbers of zink's profile that the driver decides come from.
void stateReasons(PrecisionProfile::Reasons& r) {
    r.subpixel =
        "GL_SUBPIXEL_BITS as zink reports it (measured 4, the GL 2.1 minimum: zink does not "
        "pass lavapipe's subPixelPrecisionBits 8 through, and lavapipe snaps vertices to 1/256 "
        "pixel, so it is at least as precise as it claims and the band takes the claim)";
    r.subtexel =
        "GL has no query for it; zink samples through lavapipe, whose VkPhysicalDeviceLimits "
        "subTexelPrecisionBits is 8 (llvmpipe's AoS sampling path underneath)";
    r.color = "GL_RED/GREEN/BLUE_BITS of the RGBA8 framebuffer object";
}

// The environment zink over lavapipe needs, set before the display is made: software
// rendering (no DRI device), the zink loader override, and a runtime folder of our own so
// that Mesa does not warn about a missing or shared one while it starts (the warnings come
// from eglInitialize and eglCreateContext). Returns the folder made.
Result<std::string> prepareEnvironment() {
    if (setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1) != 0 ||
        setenv("MESA_LOADER_DRIVER_OVERRIDE", "zink", 1) != 0)
        return Error{"gl-zink: setenv failed"};
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/shadecheck-xdg-XXXXXX";
    std::vector<char> path(pattern.begin(), pattern.end());
    path.push_back('\0');
    if (!mkdtemp(path.data()))  // mkdtemp makes it 0700
        return Error{"gl-zink: mkdtemp(" + pattern + ") failed: " + std::strerror(errno)};
    if (setenv("XDG_RUNTIME_DIR", path.data(), 1) != 0) {
        rmdir(path.data());
        return Error{"gl-zink: setenv(XDG_RUNTIME_DIR) failed"};
    }
    return std::string(path.data());
}

class EglBackend final : public Backend {
  public:
    EglBackend() = default;
    ~EglBackend() override;
    EglBackend(const EglBackend&) = delete;
    EglBackend& operator=(const EglBackend&) = delete;

    // Makes the display, context and framebuffer object, reads the renderer, version and
    // precision, and checks that Mesa loaded zink.
    std::optional<Error> start();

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
    std::optional<Error> resize(int width, int height);
    // What render and renderFloat share: the path and the case checked, then the context
    // made current (`check`); the case drawn on the path into what is bound (`draw`).
    std::optional<Error> check(const Case& c, const SceneGeometry& geometry,
                               const std::string& path);
    std::optional<Error> draw(const Case& c, const SceneGeometry& geometry,
                              const std::string& path);
    Error fail(const std::string& message) const { return Error{info_.name + ": " + message}; }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    GLuint framebuffer_ = 0;
    GLuint colorBuffer_ = 0;
    GLuint depthBuffer_ = 0;
    int width_ = 0;  // the renderbuffers' size, 0 before the first allocation
    int height_ = 0;
    BackendInfo info_;
    GlLimits limits_;
    GlslPath glsl_;        // its program lives as long as the context
    GlFloatTarget float_;  // renderFloat's framebuffer object
};

EglBackend::~EglBackend() {
    if (context_ != EGL_NO_CONTEXT) {
        if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
            if (colorBuffer_ != 0) glDeleteRenderbuffers(1, &colorBuffer_);
            if (depthBuffer_ != 0) glDeleteRenderbuffers(1, &depthBuffer_);
            float_.release();
        }
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
    }
    if (display_ != EGL_NO_DISPLAY) eglTerminate(display_);
}

// Gives the framebuffer object an RGBA8 color and a 24-bit depth renderbuffer of
// width x height, unless they already have that size.
std::optional<Error> EglBackend::resize(int width, int height) {
    if (width == width_ && height == height_) return std::nullopt;
    glBindRenderbuffer(GL_RENDERBUFFER, colorBuffer_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depthBuffer_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (auto error = takeGlError()) {
        width_ = height_ = 0;  // allocate again next time
        return fail(*error + " allocating " + size + " renderbuffers");
    }
    if (GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        status != GL_FRAMEBUFFER_COMPLETE) {
        width_ = height_ = 0;
        return fail("the " + size + " framebuffer object is incomplete (" + glErrorName(status) +
                    ")");
    }
    width_ = width;
    height_ = height;
    return std::nullopt;
}

std::optional<Error> EglBackend::start() {
    info_.name = "gl-zink";
    info_.api = "opengl";
    info_.paths = {kFixedFunctionPath, kGlslPath};
    info_.driver = "zink";

    display_ = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY)
        return fail("eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA) failed: " +
                    eglErrorHex());
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) {
        display_ = EGL_NO_DISPLAY;  // nothing to terminate
        return fail("eglInitialize failed: " + eglErrorHex());
    }
    const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
    for (const char* needed :
         {"EGL_KHR_no_config_context", "EGL_KHR_surfaceless_context", "EGL_KHR_create_context"})
        if (!hasExtension(extensions, needed))
            return fail(std::string("the EGL display lacks ") + needed);
    if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(EGL_OPENGL_API) failed");

    // GL 2.1 or later, compatibility profile, for fixed function (zink gives 4.6, enough for
    // the GLSL path's 3.30); no config, no surface.
    // clang-format off
    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION,       2,
        EGL_CONTEXT_MINOR_VERSION,       1,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
        EGL_NONE};
    // clang-format on
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT)
        return fail("eglCreateContext (GL 2.1 compatibility) failed: " + eglErrorHex());
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
        return fail("eglMakeCurrent failed: " + eglErrorHex());

    info_.renderer = glString(GL_RENDERER);
    info_.version = glString(GL_VERSION);
    // Without a Vulkan device Mesa falls back to another driver: that is not zink.
    if (info_.renderer.find("zink") == std::string::npos)
        return fail("GL_RENDERER is \"" + info_.renderer +
                    "\", not zink (is mesa-vulkan-drivers, with lavapipe, installed? Mesa keeps "
                    "the driver it loads first for the process)");

    // The framebuffer object every case draws into.
    glGenFramebuffers(1, &framebuffer_);
    glGenRenderbuffers(1, &colorBuffer_);
    glGenRenderbuffers(1, &depthBuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glBindRenderbuffer(GL_RENDERBUFFER, colorBuffer_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 1, 1);
    glBindRenderbuffer(GL_RENDERBUFFER, depthBuffer_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 1, 1);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthBuffer_);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    if (auto error = takeGlError()) return fail(*error + " making the framebuffer object");
    width_ = height_ = 1;
    if (GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER); status != GL_FRAMEBUFFER_COMPLETE)
        return fail("the framebuffer object is incomplete (" + glErrorName(status) + ")");

    // The precision the driver advertises, with the FBO bound (its color bits).
    info_.precision = queryFixedFunctionPrecision();
    stateReasons(info_.precision.reasons);

    // The largest case: the viewport's and the renderbuffers' limits.
    GLint viewportDims[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewportDims);
    GLint renderbufferSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbufferSize);
    limits_.maxWidth = std::min(viewportDims[0], renderbufferSize);
    limits_.maxHeight = std::min(viewportDims[1], renderbufferSize);
    limits_.maxTextureSize = queryMaxTextureSize();

    if (auto error = takeGlError()) return fail(*error + " while starting");
    return std::nullopt;
}

std::optional<Error> EglBackend::check(const Case& c, const SceneGeometry& geometry,
                                       const std::string& path) {
    if (path != kFixedFunctionPath && path != kGlslPath)
        return Error{unknownPathReason(info_, path)};
    if (auto reason = fixedFunctionInvalid(c, geometry, limits_))
        return fail("case " + c.id + ": " + *reason);
    // Released first: an OSMesa context made current since (it shares libglapi's current
    // context) leaves EGL believing ours is still current, and eglMakeCurrent would do nothing.
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
        return fail("eglMakeCurrent failed: " + eglErrorHex());
    return std::nullopt;
}

std::optional<Error> EglBackend::draw(const Case& c, const SceneGeometry& geometry,
                                      const std::string& path) {
    auto drawn = path == kGlslPath ? glsl_.draw(c, geometry) : drawFixedFunction(c, geometry);
    if (!drawn) return fail("case " + c.id + ": " + drawn.error().message);
    return std::nullopt;
}

Result<Image> EglBackend::render(const Case& c, const SceneGeometry& geometry,
                                 const std::string& path) {
    if (auto error = check(c, geometry, path)) return *error;
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    if (auto error = resize(c.width, c.height)) return *error;
    if (auto error = draw(c, geometry, path)) return *error;

    // Tightly packed rows from the bottom (GL 4.3.2); the Image's row 0 is the top.
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    const std::size_t rowBytes = static_cast<std::size_t>(c.width) * 4;
    std::vector<std::uint8_t> pixels(rowBytes * static_cast<std::size_t>(c.height));
    glReadPixels(0, 0, c.width, c.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    if (auto error = takeGlError()) return fail("case " + c.id + ": " + *error + " reading back");

    Image image(c.width, c.height);
    for (int y = 0; y < c.height; ++y)
        std::memcpy(image.pixel(0, y),
                    pixels.data() + static_cast<std::size_t>(c.height - 1 - y) * rowBytes,
                    rowBytes);
    return image;
}

// The same draw into the float target instead of the RGBA8 framebuffer object.
Result<FloatReadback> EglBackend::renderFloat(const Case& c, const SceneGeometry& geometry,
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

Result<std::unique_ptr<Backend>> createEglZinkBackend() {
    auto runtimeDir = prepareEnvironment();
    if (!runtimeDir) return runtimeDir.error();
    auto backend = std::make_unique<EglBackend>();
    auto error = backend->start();
    // Mesa needs the folder only while it starts; the harness ends its workers with _exit,
    // so a destructor would never remove it. XDG_RUNTIME_DIR keeps naming it.
    rmdir(runtimeDir->c_str());
    if (error) return *error;
    return std::unique_ptr<Backend>(std::move(backend));
}

}  // namespace shadecheck
