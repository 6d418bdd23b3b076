// The analytic ray caster as a backend: `shadecheck render --backend analytic` draws the
// exact surfaces (no tessellation), lit per pixel with the exact normal.
#pragma once

#include <memory>

#include "backend.h"

namespace shadecheck {

std::unique_ptr<Backend> createAnalyticBackend();

}  // namespace shadecheck
