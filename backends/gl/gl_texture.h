// A case's texture as a GL texture object, the same for both GL paths: the upload with the
// case's unpack alignment, its wrap modes and filters, and the check that the driver kept
// the 8 bits a channel the reference assumes.
#pragma once

#include "case.h"
#include "result.h"

namespace shadecheck {

// How the internal format is named: unsized (GL_RGB, GL_RGBA: the lecture's glTexImage2D
// call, the driver picks the storage, GL 2.1 section 3.8.1) or sized (GL_RGB8, GL_RGBA8).
enum class TextureStorage { unsized, sized };

// Creates a 2D texture object holding `tex` as its one level, bound to the active texture
// unit, with its wrap modes and filters (GL 2.1 sections 3.6.4, 3.8.1, 3.8.4); `name`
// receives it, and the caller deletes it. An Error when the driver stored fewer than 8 bits
// in a channel.
Result<void> createTexture2D(const Texture& tex, TextureStorage storage, unsigned int& name);

}  // namespace shadecheck
