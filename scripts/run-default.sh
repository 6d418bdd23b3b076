#!/usr/bin/env bash
# From a fresh clone to a report: installs the Debian packages, builds, and runs every case
# on every OpenGL driver of this machine. Prints where the HTML report is.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs="$(nproc)"
cmake --preset default
cmake --build --preset default --parallel "$jobs"
# Exit 1 (a driver failed a case) still leaves a complete report to read.
status=0
./build/apps/shadecheck/shadecheck run --backends all --out build/report || status=$?
exit "$status"
