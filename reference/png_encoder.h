// An 8-bit RGBA image as the bytes of a PNG file (the PNG specification, ISO/IEC 15948):
// the signature, IHDR, the deflated rows in IDAT chunks, IEND. The report writes thousands
// of these a run; libpng's writer with zlib took about twice as long (below).
#pragma once

#include <vector>

#include "image.h"

namespace shadecheck {

// The PNG of `image`, 8 bits a channel, not interlaced:
//   * truecolor (color type 2) where every pixel's alpha is 255, else truecolor with alpha
//     (6): a decoder gives back the same RGBA either way, and an opaque image has a quarter
//     fewer bytes to deflate;
//   * every row filtered by Sub (each byte less the same channel's byte of the pixel to its
//     left), one zlib stream deflated by libdeflate at level 2, cut into IDAT chunks of at
//     most 1 MiB.
// Measured on this machine, writePng of the 3780 images of a default run and of the 13 of a
// 1024 x 1024 lit, textured torus (8 of them with a transparent background), files included:
//   libpng, zlib level 4, RGBA always:  942-1173 ms, 6.61 MB;  torus 323-328 ms, 3.02 MB
//   this, libdeflate level 2:            645-666 ms, 6.07 MB;  torus 154 ms, 2.94 MB
// Deflating alone, levels 3, 4 and 6 took 9-11%, 17-22% and 62-99% longer than level 2 for
// files 1% larger to 12% smaller. Empty where the image is malformed (its size disagrees
// with its pixels, or a side is below 1) or libdeflate cannot allocate its compressor.
std::vector<unsigned char> encodePng(const Image& image);

}  // namespace shadecheck
