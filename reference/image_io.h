// PNG files read through libpng and written by png_encoder.h, OpenEXR files through OpenEXR:
// the codecs OpenImageIO itself uses, called directly. Linking OpenImageIO loads about 270
// shared libraries, which cost every process 0.45 s of start-up here (docs/design.md);
// libpng, libdeflate and OpenEXR load 8.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image.h"
#include "result.h"

namespace shadecheck {

// The largest PNG readPng admits, in bytes: a 4096 x 4096 RGBA image of 16-bit channels
// stored without compression (134 MB) fits.
inline constexpr std::uintmax_t maxPngBytes = std::uintmax_t{256} << 20;

// A PNG file's pixels as 8-bit RGBA, row 0 at the top, as the file stores them: a palette
// expanded, grey replicated, a tRNS chunk made alpha, a missing alpha opaque, 16-bit channels
// rounded to the nearest 8-bit value, and no gamma or color space applied (glTexImage2D takes
// texels as given, unpremultiplied). Only a regular file is read
// (a FIFO, a device, a directory or a socket is an Error at once, never a read that waits),
// only a PNG by its 8-byte signature (a JPEG named .png is an Error), and only one whose IHDR
// header gives a width and height of at most maxSide: the header is checked before anything
// of the image's size is allocated, and the file must be at most maxPngBytes long.
Result<Image> readPng(const std::string& path, int maxSide);
// What readPng does with a file's bytes once read: the signature and the IHDR header
// checked, then the image decoded. `name` is the file the errors name.
Result<Image> decodePng(const std::vector<unsigned char>& bytes, int maxSide,
                        const std::string& name);
// Writes encodePng's bytes (png_encoder.h) to the file, whole or not at all (a temporary file
// renamed into place).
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
