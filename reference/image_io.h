// PNG files, through OpenImageIO. A library of its own: OpenImageIO costs every process
// that links it ~350 ms at start (platform-notes.md), which the unit tests need not pay.
#pragma once

#include <string>

#include "image.h"
#include "result.h"

namespace shadecheck {

Result<Image> readPng(const std::string& path);
// Writes the file whole or not at all (a temporary file renamed into place).
Result<bool> writePng(const std::string& path, const Image& image);

}  // namespace shadecheck
