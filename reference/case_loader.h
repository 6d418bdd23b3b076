// A case as the harness uses it: its file parsed (case_parser.h), its textures read from
// their PNG files (image_io.h) or generated (texture.h).
#pragma once

#include <string>

#include "case.h"
#include "result.h"

namespace shadecheck {

// Fills Texture::image of every object's texture and normal map: a FileImage is read from its
// PNG (the path relative to the directory of c.path) and converted to the texture's format
// (grey is replicated, a missing alpha is opaque, RGB drops alpha); a procedural source is
// generateTexels (texture.h). Row 0 of a TexelImage is t = 0, the first row glTexImage2D
// receives, which GL draws at the bottom; a PNG stores its top row first, so the file's rows
// are reversed: the picture appears upright on a quad whose t grows upward. An Error names
// the object and the file.
Result<void> loadTextures(Case& c);

// A case as the harness uses it: parsed (case_parser.h), its textures loaded or generated.
// Problems with either come back as file:line:col or file-naming messages.
Result<Case> loadCase(const std::string& path, const std::string& id);

}  // namespace shadecheck
