// PNG files, through OpenImageIO. A library of its own: OpenImageIO costs every process
// that links it ~350 ms at start (platform-notes.md), which the unit tests need not pay.
#pragma once

#include <string>
#include <vector>

#include "case.h"
#include "case_parser.h"
#include "image.h"
#include "result.h"

namespace shadecheck {

Result<Image> readPng(const std::string& path);
// Writes the file whole or not at all (a temporary file renamed into place).
Result<void> writePng(const std::string& path, const Image& image);

// A float image as OpenEXR (32-bit float, ZIP-compressed scanlines):
// `channels` names the channels, `values` holds width * height * channels.size() floats,
// pixel after pixel, row 0 at the top. Whole or not at all, like writePng. OpenEXR keeps
// channels sorted by name (readers give them back in that order): name them in that order.
Result<void> writeExr(const std::string& path, int width, int height,
                      const std::vector<std::string>& channels, const std::vector<float>& values);

// What writeExr wrote: the channel names and the values, as floats.
struct FloatImage {
    int width = 0;
    int height = 0;
    std::vector<std::string> channels;
    std::vector<float> values;  // width * height * channels.size(), row 0 at the top
};
Result<FloatImage> readExr(const std::string& path);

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
