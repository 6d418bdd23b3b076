// glext.h declares the framebuffer objects of GL 3.0 only with this defined, before the first
// GL header (platform-notes.md).
#define GL_GLEXT_PROTOTYPES
#include "float_target.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstring>
#include <vector>

#include "fixed_function.h"

namespace shadecheck {

std::optional<std::string> GlFloatTarget::bind(int width, int height) {
    if (framebuffer_ == 0) {
        glGenFramebuffers(1, &framebuffer_);
        glGenRenderbuffers(1, &color_);
        glGenRenderbuffers(1, &depth_);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    if (width != width_ || height != height_) {
        glBindRenderbuffer(GL_RENDERBUFFER, color_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        width_ = width;
        height_ = height;
    }
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (auto error = takeGlError()) {
        width_ = height_ = 0;  // allocate again next time
        return *error + " making the " + size + " RGBA32F framebuffer object";
    }
    if (GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        status != GL_FRAMEBUFFER_COMPLETE) {
        width_ = height_ = 0;
        return "the " + size + " RGBA32F framebuffer object is incomplete (" + glErrorName(status) +
               ")";
    }
    return std::nullopt;
}

Result<FloatReadback> GlFloatTarget::read(int width, int height) {
    // Rows from the bottom (GL 4.3.2), tightly packed; the image's row 0 is the top.
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    std::vector<float> rgba(pixels * 4), depth(pixels);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    unbind();
    if (auto error = takeGlError()) return Error{*error + " reading the float target back"};

    FloatReadback image(width, height);
    image.depth.resize(pixels);
    const std::size_t row = static_cast<std::size_t>(width);
    for (int y = 0; y < height; ++y) {
        const std::size_t from = static_cast<std::size_t>(height - 1 - y) * row;
        std::memcpy(image.pixel(0, y), &rgba[from * 4], row * 4 * sizeof(float));
        std::memcpy(&image.depth[image.index(0, y)], &depth[from], row * sizeof(float));
    }
    return image;
}

void GlFloatTarget::unbind() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void GlFloatTarget::release() {
    if (framebuffer_ == 0) return;
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
    framebuffer_ = color_ = depth_ = 0;
    width_ = height_ = 0;
}

}  // namespace shadecheck
