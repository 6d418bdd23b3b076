// PNG files, through OpenImageIO. A library of its own: OpenImageIO costs every process
// that links it ~350 ms at start (platform-notes.md), which the unit tests need not pay.
#pragma once

#include <string>
#include <vector>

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

}  // namespace shadecheck
