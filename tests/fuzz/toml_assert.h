// Included first into every fuzzed source (-include): toml++ without its assertions, as
// Debian's release build of it has them (CMakeLists.txt says why).
#pragma once
#define TOML_ASSERT(expr) static_assert(true)
