#!/usr/bin/env bash
# Configures, builds and runs every test through ctest: the unit tests and one conformance
# test per case and backend. Run scripts/install-deps.sh once before.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
cmake --preset default
cmake --build --preset default --parallel "$jobs"
ctest --preset default --parallel "$jobs"
