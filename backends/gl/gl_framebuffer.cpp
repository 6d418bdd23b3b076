// A framebuffer object of two renderbuffers (gl_framebuffer.h).

// glext.h declares the framebuffer objects of GL 3.0 only with this defined, before the first
// GL header (platform-notes.md).
#define GL_GLEXT_PROTOTYPES
#include "gl_framebuffer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

#include "gl_core.h"

namespace shadecheck {

Result<void> GlFramebuffer::bind(int width, int height) {
    const bool float32 = format_ == Format::rgba32f;
    if (framebuffer_ == 0) {
        glGenFramebuffers(1, &framebuffer_);
        glGenRenderbuffers(1, &color_);
        glGenRenderbuffers(1, &depth_);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    if (width != width_ || height != height_) {
        glBindRenderbuffer(GL_RENDERBUFFER, color_);
        glRenderbufferStorage(GL_RENDERBUFFER, float32 ? GL_RGBA32F : GL_RGBA8, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorage(
            GL_RENDERBUFFER, float32 ? GL_DEPTH_COMPONENT32F : GL_DEPTH_COMPONENT24, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        width_ = width;
        height_ = height;
    }
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    const std::string what = "the " + std::to_string(width) + "x" + std::to_string(height) +
                             (float32 ? " RGBA32F" : " RGBA8") + " framebuffer object";
    if (Result<void> made = takeGlError("making " + what); !made) {
        width_ = height_ = 0;  // allocate again next time
        return made;
    }
    if (GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        status != GL_FRAMEBUFFER_COMPLETE) {
        width_ = height_ = 0;
        return Error{what + " is incomplete (" + glErrorName(status) + ")"};
    }
    return {};
}

void GlFramebuffer::unbind() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void GlFramebuffer::release() {
    if (framebuffer_ == 0) return;
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
    framebuffer_ = color_ = depth_ = 0;
    width_ = height_ = 0;
}

}  // namespace shadecheck
