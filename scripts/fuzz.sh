#!/usr/bin/env bash
# The fuzz preset (docs/fuzzing.md): configures build-fuzz with Clang, builds only the two
# libFuzzer targets (nothing of the backends or the harness) and runs the ctests labelled
# fuzz: each target for SHADECHECK_FUZZ_SECONDS (45 s) on a fresh corpus from its seeds.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset fuzz
cmake --build --preset fuzz --parallel "$(nproc)"
ctest --preset fuzz --parallel "$(nproc)"
