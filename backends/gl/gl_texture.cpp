// A case's texture as a GL texture object (gl_texture.h).
#include "gl_texture.h"

#include <GL/gl.h>

#include <cstdint>
#include <string>
#include <vector>

#include "texture.h"

namespace shadecheck {
namespace {

GLint glWrap(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::repeat:
            return GL_REPEAT;
        case TextureWrap::clampToEdge:
            return GL_CLAMP_TO_EDGE;
        case TextureWrap::mirroredRepeat:
            return GL_MIRRORED_REPEAT;
    }
    return GL_REPEAT;
}

GLint glFilter(TextureFilter filter) {
    return filter == TextureFilter::nearest ? GL_NEAREST : GL_LINEAR;
}

}  // namespace

Result<void> createTexture2D(const Texture& tex, TextureStorage storage, unsigned int& name) {
    const TexelImage& image = tex.image;
    const std::vector<std::uint8_t> rows = paddedRows(image, tex.unpackAlignment);
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, tex.unpackAlignment);
    const bool rgb = tex.format == TexelFormat::rgb;
    const GLenum format = rgb ? GL_RGB : GL_RGBA;
    const GLint internal =
        storage == TextureStorage::sized ? (rgb ? GL_RGB8 : GL_RGBA8) : static_cast<GLint>(format);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, image.width, image.height, 0, format, GL_UNSIGNED_BYTE,
                 rows.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(tex.wrapS));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(tex.wrapT));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, glFilter(tex.minFilter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, glFilter(tex.magFilter));

    GLint bits[4] = {0, 0, 0, 0};
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &bits[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_GREEN_SIZE, &bits[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BLUE_SIZE, &bits[2]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &bits[3]);
    for (int ch = 0; ch < image.channels(); ++ch)
        if (bits[ch] < 8)
            return Error{"the driver stored the texture with " + std::to_string(bits[ch]) +
                         " bits in channel " + std::to_string(ch) + ", fewer than 8"};
    return {};
}

}  // namespace shadecheck
