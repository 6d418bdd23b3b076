// The GL state, queries and read-back every GL backend and path share (gl_core.h).

// glext.h declares the post-1.1 entry points only with this defined (platform-notes.md), and
// it must come before the first GL header, whichever header includes it.
#define GL_GLEXT_PROTOTYPES
#include "gl_core.h"

#include <GL/gl.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

namespace shadecheck {
namespace {

GLenum glDepthFuncOf(DepthFunc f) {
    switch (f) {
        case DepthFunc::never:
            return GL_NEVER;
        case DepthFunc::less:
            return GL_LESS;
        case DepthFunc::equal:
            return GL_EQUAL;
        case DepthFunc::lequal:
            return GL_LEQUAL;
        case DepthFunc::greater:
            return GL_GREATER;
        case DepthFunc::notequal:
            return GL_NOTEQUAL;
        case DepthFunc::gequal:
            return GL_GEQUAL;
        case DepthFunc::always:
            return GL_ALWAYS;
    }
    return GL_LESS;
}

// Tightly packed rows from the bottom (GL 2.1 section 4.3.2), each row starting on an
// `alignment`-byte boundary: a whole number of pixels for the formats read here.
void setPackState(GLint alignment) {
    glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
}

// Copies `height` rows of `rowBytes` from GL's bottom-up order into top-down order.
void flipRows(const void* from, void* to, std::size_t rowBytes, int height) {
    for (int y = 0; y < height; ++y)
        std::memcpy(static_cast<std::uint8_t*>(to) + static_cast<std::size_t>(y) * rowBytes,
                    static_cast<const std::uint8_t*>(from) +
                        static_cast<std::size_t>(height - 1 - y) * rowBytes,
                    rowBytes);
}

}  // namespace

void setGlEnabled(unsigned int capability, bool enabled) {
    if (enabled)
        glEnable(capability);
    else
        glDisable(capability);
}

std::string glString(unsigned int name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}

std::string glErrorName(unsigned int error) {
    switch (error) {
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_STACK_OVERFLOW:
            return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW:
            return "GL_STACK_UNDERFLOW";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        default:
            break;
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", error);
    return std::string("GL error ") + hex;
}

void clearGlErrors() {
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) continue;
}

Result<void> takeGlError(const std::string& during) {
    if (GLenum error = glGetError(); error != GL_NO_ERROR)
        return Error{during.empty() ? glErrorName(error) : glErrorName(error) + " " + during};
    return {};
}

void setSharedFixedState() {
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    glClearDepth(1.0);
    glDepthFunc(GL_LESS);
    // Client memory is read as paddedRows() lays it out: only the alignment varies (3.6.4).
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
}

void clearAndSetRasterState(const Case& c) {
    glViewport(0, 0, c.width, c.height);
    glClearColor(static_cast<GLfloat>(c.background.x), static_cast<GLfloat>(c.background.y),
                 static_cast<GLfloat>(c.background.z), static_cast<GLfloat>(c.background.w));
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    setGlEnabled(GL_DEPTH_TEST, c.render.depthTest);
    glDepthFunc(glDepthFuncOf(c.render.depthFunc));
    glFrontFace(c.render.frontFace == FrontFace::ccw ? GL_CCW : GL_CW);
}

DrawLimits queryGlDrawLimits(int bufferWidth, int bufferHeight) {
    GLint viewportDims[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewportDims);
    GLint maxTextureSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTextureSize);
    DrawLimits limits;
    limits.maxWidth = std::min(viewportDims[0], bufferWidth);
    limits.maxHeight = std::min(viewportDims[1], bufferHeight);
    limits.maxTextureSize = std::max<GLint>(maxTextureSize, 64);
    limits.textureSizeName = "GL_MAX_TEXTURE_SIZE";
    limits.lightsName = "GL_MAX_LIGHTS";
    limits.maxVertices = static_cast<std::size_t>(std::numeric_limits<GLsizei>::max());
    limits.drawCallName = "glDrawArrays";
    return limits;
}

PrecisionProfile queryGlPrecision() {
    GLint subpixelBits = 0, redBits = 0, greenBits = 0, blueBits = 0;
    glGetIntegerv(GL_SUBPIXEL_BITS, &subpixelBits);
    glGetIntegerv(GL_RED_BITS, &redBits);
    glGetIntegerv(GL_GREEN_BITS, &greenBits);
    glGetIntegerv(GL_BLUE_BITS, &blueBits);
    PrecisionProfile p;
    p.subpixelBits = subpixelBits;
    p.subtexelBits = 8;
    p.filteredValueBits = 8;
    p.colorBits = std::min({redBits, greenBits, blueBits});
    p.relativeError = 1e-5;
    p.reasons.filteredValue = filteredValueReason(p.filteredValueBits);
    p.reasons.relativeError = relativeErrorReason();
    p.reasons.provokingVertex =
        "GL's last (GL 2.1 section 2.14.7); the GLSL path asks for it with "
        "glProvokingVertex(GL_LAST_VERTEX_CONVENTION)";
    return p;
}

Result<Image> readImage8(int width, int height) {
    setPackState(1);
    const std::size_t rowBytes = static_cast<std::size_t>(width) * 4;
    std::vector<std::uint8_t> pixels(rowBytes * static_cast<std::size_t>(height));
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    if (Result<void> read = takeGlError("reading back"); !read) return read.error();
    Image image(width, height);
    flipRows(pixels.data(), image.pixel(0, 0), rowBytes, height);
    return image;
}

Result<FloatReadback> readFloatImage(int width, int height) {
    setPackState(4);
    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    std::vector<float> rgba(pixels * 4), depth(pixels);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    if (Result<void> read = takeGlError("reading the float target back"); !read)
        return read.error();
    FloatReadback image(width, height);
    image.depth.resize(pixels);
    const std::size_t row = static_cast<std::size_t>(width);
    flipRows(rgba.data(), image.pixel(0, 0), row * 4 * sizeof(float), height);
    flipRows(depth.data(), image.depth.data(), row * sizeof(float), height);
    return image;
}

}  // namespace shadecheck
