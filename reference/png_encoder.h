// An 8-bit RGBA image as the bytes of a PNG file (the PNG specification, ISO/IEC 15948):
// the signature, IHDR, the deflated rows in IDAT chunks, IEND. The report writes thousands
// of these a run; libpng with zlib, at the same settings, took about twice as long.
#pragma once

#include <vector>

#include "image.h"

namespace shadecheck {

// The PNG of `image`, 8 bits a channel, not interlaced:
//   * truecolor (color type 2) where every pixel's alpha is 255, else truecolor with alpha
//     (6): a decoder gives back the same RGBA either way, and an opaque image deflates in a
//     quarter fewer bytes;
//   * every row filtered by Sub (each byte less the same channel's byte of the pixel to its
//     left), one zlib stream deflated by libdeflate at level 2, cut into IDAT chunks of at
//     most 1 MiB.
// Measured on this machine, on the 3780 images of a default run and the 13 of a 1024 x 1024
// lit, textured torus (filtering and deflating; libpng's writer at zlib's level 4 before):
//   libpng, zlib level 4, RGBA:        424 ms, 6.10 MB;  torus 319 ms, 3.03 MB
//   libdeflate level 2, RGB if opaque: 214 ms, 5.65 MB;  torus 129 ms, 2.67 MB
// (levels 3 to 6 took 6% to 70% longer for files 1% to 10% smaller). Empty where the image
// is malformed (its size disagrees with its pixels, or a side is below 1) or memory runs out.
std::vector<unsigned char> encodePng(const Image& image);

}  // namespace shadecheck
