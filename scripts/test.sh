#!/usr/bin/env bash
# Configures, builds and runs every test through ctest: the unit tests and one conformance
# test per case and backend (preset default); then, under AddressSanitizer and
# UndefinedBehaviorSanitizer (preset sanitize, Clang; docs/ci.md), the reference's unit tests,
# the catalogue through the reference, a subset of the conformance tests and the stress test;
# and the fuzzers for a bounded time (preset fuzz, scripts/fuzz.sh).
# SHADECHECK_SANITIZE=0 skips the last two. Run scripts/install-deps.sh once before.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
cmake --preset default
cmake --build --preset default --parallel "$jobs"
ctest --preset default --parallel "$jobs"
if [ "${SHADECHECK_SANITIZE:-1}" != 0 ]; then
    cmake --preset sanitize
    cmake --build --preset sanitize --parallel "$jobs"
    ctest --preset sanitize --parallel "$jobs"
    bash scripts/fuzz.sh
fi
