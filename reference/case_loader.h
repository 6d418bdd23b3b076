// A case as the harness uses it: its file parsed (case_parser.h), its textures read from
// their PNG files (image_io.h) or generated (texture.h).
#pragma once

#include <string>

#include "case.h"
#include "result.h"

namespace shadecheck {

// A PNG texture's width and height are at most this, as a generated texture's are
// (case_parser.cpp); readPng checks the file's header before it decodes the image.
inline constexpr int maxTextureSide = 4096;

// Where a case's texture files may lie.
struct TextureAccess {
    // The cases tree (the folder given to run or list): a texture file must resolve, its
    // symbolic links followed, to a path below it. Empty: the case file's own folder.
    std::string casesRoot;
    bool allowOutside = false;  // --allow-textures-outside-cases: any path
};

// Fills Texture::image of every object's texture and normal map: a FileImage is read from its
// PNG (the path relative to the directory of c.path, inside `access`'s tree, a regular file
// of at most maxTextureSide^2 texels, image_io.h) and converted to the texture's format
// (grey is replicated, a missing alpha is opaque, RGB drops alpha); a procedural source is
// generateTexels (texture.h). Row 0 of a TexelImage is t = 0, the first row glTexImage2D
// receives, which GL draws at the bottom; a PNG stores its top row first, so the file's rows
// are reversed: the picture appears upright on a quad whose t grows upward. An Error is
// placed at the texture's `path` in the case file and names the object and the path as
// written; a path outside the tree gets the same message whether its file exists or not.
Result<void> loadTextures(Case& c, const TextureAccess& access = {});

// A case as the harness uses it: parsed (case_parser.h), its textures loaded or generated.
// Problems with either come back as file:line:col messages.
Result<Case> loadCase(const std::string& path, const std::string& id,
                      const TextureAccess& access = {});

}  // namespace shadecheck
