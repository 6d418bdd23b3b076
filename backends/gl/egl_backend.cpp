// The EGL backend: one surfaceless display, one compatibility-profile context and one
// framebuffer object per backend object, reused for every case; the rest is GlBackend's.

// glext.h declares the post-1.1 entry points (the framebuffer objects of GL 3.0) only with
// this defined, before the first GL header (platform-notes.md).
#define GL_GLEXT_PROTOTYPES
#include "egl_backend.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "gl_backend.h"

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

class EglBackend final : public GlBackend {
  public:
    EglBackend() = default;
    ~EglBackend() override;
    EglBackend(const EglBackend&) = delete;
    EglBackend& operator=(const EglBackend&) = delete;

    // Makes the display, context and framebuffer object, reads the renderer, version and
    // precision, and checks that Mesa loaded zink.
    Result<void> start();

  private:
    Result<void> makeCurrent(int width, int height) override;

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    GlFramebuffer framebuffer_{GlFramebuffer::Format::rgba8};  // what every case draws into
};

EglBackend::~EglBackend() {
    if (context_ != EGL_NO_CONTEXT) {
        if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            GlFramebuffer::unbind();
            framebuffer_.release();
            releaseFloatTarget();
        }
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
    }
    if (display_ != EGL_NO_DISPLAY) eglTerminate(display_);
}

// The context current, its framebuffer object bound with renderbuffers of width x height
// (reallocated when the size differs from the last case's).
Result<void> EglBackend::makeCurrent(int width, int height) {
    // Released first: an OSMesa context made current since (it shares libglapi's current
    // context) leaves EGL believing ours is still current, and eglMakeCurrent would do nothing.
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
        return Error{"eglMakeCurrent failed: " + eglErrorHex()};
    return framebuffer_.bind(width, height);
}

Result<void> EglBackend::start() {
    info_.name = "gl-zink";
    display_ = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY)
        return Error{"eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA) failed: " +
                     eglErrorHex()};
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) {
        display_ = EGL_NO_DISPLAY;  // nothing to terminate
        return Error{"eglInitialize failed: " + eglErrorHex()};
    }
    const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
    for (const char* needed :
         {"EGL_KHR_no_config_context", "EGL_KHR_surfaceless_context", "EGL_KHR_create_context"})
        if (!hasExtension(extensions, needed))
            return Error{std::string("the EGL display lacks ") + needed};
    if (!eglBindAPI(EGL_OPENGL_API)) return Error{"eglBindAPI(EGL_OPENGL_API) failed"};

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
        return Error{"eglCreateContext (GL 2.1 compatibility) failed: " + eglErrorHex()};

    // The framebuffer object bound, for its color bits in the precision; the largest case is
    // within the renderbuffers' limit. Without a Vulkan device Mesa falls back to another
    // driver: that is not zink.
    if (Result<void> current = makeCurrent(1, 1); !current) return current;
    GLint renderbufferSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbufferSize);
    if (Result<void> described = describeContext(
            "zink",
            "is mesa-vulkan-drivers, with lavapipe, installed? Mesa keeps the driver it loads "
            "first for the process",
            renderbufferSize, renderbufferSize);
        !described)
        return described;
    stateReasons(info_.precision.reasons);
    return {};
}

}  // namespace

Result<std::unique_ptr<Backend>> createEglZinkBackend() {
    auto runtimeDir = prepareEnvironment();
    if (!runtimeDir) return runtimeDir.error();
    auto backend = std::make_unique<EglBackend>();
    Result<void> started = backend->start();
    // Mesa needs the folder only while it starts; the harness ends its workers with _exit,
    // so a destructor would never remove it. XDG_RUNTIME_DIR keeps naming it.
    rmdir(runtimeDir->c_str());
    if (!started) return Error{"gl-zink: " + started.error().message};
    return std::unique_ptr<Backend>(std::move(backend));
}

}  // namespace shadecheck
