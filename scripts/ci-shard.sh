#!/usr/bin/env bash
# The conformance run split over CI jobs (docs/ci.md), the same script in every engine and
# locally (ctest ci.shards):
#   scripts/ci-shard.sh run K N OUT [run options...]    shard K of N into OUT
#   scripts/ci-shard.sh merge OUT SHARD_DIR...           the shards joined into OUT
# A shard job succeeds when its run is complete, whatever the drivers did (run's exit 1: an
# unexpected result is a finding, shown by the merge); bad input or usage (exit 2) fails it.
# The merge job fails (exit 1) when the joined run has an unexpected result.
# SHADECHECK names the binary (default: the preset's build).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
shadecheck="${SHADECHECK:-$root/build/apps/shadecheck/shadecheck}"
usage() {
    echo "usage: $0 run K N OUT [run options...] | $0 merge OUT SHARD_DIR..." >&2
    exit 2
}
[ $# -ge 1 ] || usage
case "$1" in
    run)
        [ $# -ge 4 ] || usage
        k="$2" n="$3" out="$4"
        shift 4
        status=0
        "$shadecheck" run --fraction "$n" --fraction-start "$k" \
            --baseline "$root/tests/conformance/baseline.txt" --out "$out" "$@" || status=$?
        if [ "$status" -eq 1 ]; then
            echo "ci-shard: shard $k of $n has unexpected results; the merge reports them"
            exit 0
        fi
        exit "$status"
        ;;
    merge)
        [ $# -ge 3 ] || usage
        out="$2"
        shift 2
        exec "$shadecheck" merge "$@" --out "$out"
        ;;
    *) usage ;;
esac
