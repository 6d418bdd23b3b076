// The reference as a backend: `shadecheck render --backend reference` draws its nominal,
// correctly rounded image.
#pragma once

#include <memory>

#include "backend.h"

namespace shadecheck {

std::unique_ptr<Backend> createReferenceBackend();

}  // namespace shadecheck
