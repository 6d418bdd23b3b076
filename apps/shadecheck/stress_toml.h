// A Case written as a case file (docs/cases.md): what `shadecheck stress` puts on disk, so
// that its scenes run through the ordinary harness and can be run again one by one.
#pragma once

#include <string>

#include "case.h"

namespace shadecheck {

// The case as TOML that parseCaseText reads back to the same case: every key the case uses
// is written (with every number as its shortest round-trip decimal, so each double comes back
// bit for bit), and none that the parser would call unused (a material only with lighting
// on, a color only with it off, fovy only for a perspective camera, ...). The id and path
// are not written (they come from the file's place); textures' loaded texels neither (a
// file texture keeps its path). Perturbations are not written: a stress scene has none.
std::string caseToml(const Case& c);

}  // namespace shadecheck
