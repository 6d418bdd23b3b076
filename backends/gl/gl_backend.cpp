// The GL backends' shared drawing and read-back (gl_backend.h).
#include "gl_backend.h"

#include <GL/gl.h>

#include "fixed_function_path.h"
#include "gl_core.h"

namespace shadecheck {

std::optional<std::string> GlBackend::unsupportedReason(const Case& c,
                                                        const std::string& path) const {
    if (path == kFixedFunctionPath) return fixedFunctionUnsupported(c);
    if (path == kGlslPath) return std::nullopt;
    return unknownPathReason(info_, path);
}

Result<void> GlBackend::describeContext(const std::string& driver, const std::string& why,
                                        int maxBufferWidth, int maxBufferHeight) {
    info_.api = "opengl";
    info_.paths = {kFixedFunctionPath, kGlslPath};
    info_.driver = driver;
    info_.renderer = glString(GL_RENDERER);
    info_.version = glString(GL_VERSION);
    if (info_.renderer.find(driver) == std::string::npos)
        return Error{"GL_RENDERER is \"" + info_.renderer + "\", not " + driver + " (" + why + ")"};
    info_.precision = queryGlPrecision();
    limits_ = queryGlDrawLimits(maxBufferWidth, maxBufferHeight);
    return takeGlError("while starting");
}

Result<void> GlBackend::draw(const Case& c, const SceneGeometry& geometry, const std::string& path,
                             bool floatTarget) {
    if (Result<void> drawable = checkDrawable(c, geometry, limits_); !drawable) return drawable;
    if (Result<void> current = makeCurrent(c.width, c.height); !current) return current;
    if (floatTarget)
        if (Result<void> bound = float_.bind(c.width, c.height); !bound) return bound;
    return path == kGlslPath ? glsl_.draw(c, geometry) : drawFixedFunction(c, geometry);
}

template <class T>
Result<T> GlBackend::drawAndRead(const Case& c, const SceneGeometry& geometry,
                                 const std::string& path, bool floatTarget,
                                 Result<T> (*read)(int width, int height)) {
    if (path != kFixedFunctionPath && path != kGlslPath)
        return Error{unknownPathReason(info_, path)};
    Result<void> drawn = draw(c, geometry, path, floatTarget);
    Result<T> image = drawn ? read(c.width, c.height) : Result<T>(drawn.error());
    if (floatTarget) GlFramebuffer::unbind();
    if (!image) return Error{info_.name + ": case " + c.id + ": " + image.error().message};
    return image;
}

Result<Image> GlBackend::render(const Case& c, const SceneGeometry& geometry,
                                const std::string& path) {
    return drawAndRead(c, geometry, path, false, readImage8);
}

Result<FloatReadback> GlBackend::renderFloat(const Case& c, const SceneGeometry& geometry,
                                             const std::string& path) {
    return drawAndRead(c, geometry, path, true, readFloatImage);
}

}  // namespace shadecheck
