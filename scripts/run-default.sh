#!/usr/bin/env bash
# From a fresh clone to a report: installs the Debian packages, builds, and runs every case
# on every OpenGL driver of this machine. Prints where the HTML report is.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs="$(nproc)"
cmake --preset default
cmake --build --preset default --parallel "$jobs"
# A driver that fails a case (exit 1) is a finding of the run, not a failure of this
# script: the report is complete either way. Bad input or usage (exit 2) is a failure.
status=0
# The project's baseline: known failures count as expected-fail, shown with their reason.
# One job per core: the backends' workers render side by side (same results, any --jobs).
./build/apps/shadecheck/shadecheck run --backends all --baseline tests/conformance/baseline.txt \
    --jobs "$(nproc)" --out build/report || status=$?
if [ "$status" -eq 1 ]; then
    echo "run-default: some results were unexpected; the report shows which and why"
    exit 0
fi
exit "$status"
