#!/usr/bin/env bash
# Quality benchmark: mean-curvature error of estimate_mls_curvature() against analytic truth on a sphere,
# a torus and a height field, at several densities, with given and with estimated normals.
#
#   benchmarks/Ridge_valley_3/Quality/run_quality.sh [BINARY] [options of the binary, e.g. --n 2000,8000 --radius-factor 6]
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
bin=$root/build-bench/benchmarks/Ridge_valley_3/bench_estimate_mls_curvature
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then bin=$1; shift; fi  # a first argument not starting with '-'
[ -x "$bin" ] || { echo "no benchmark binary at $bin: build with -DRIDGE_VALLEY_3_BUILD_BENCHMARKS=ON" >&2; exit 1; }
"$bin" --quality "$@"
