#!/usr/bin/env bash
# Runs the detection benchmark (detect_ridge_valley_points, extract_ridge_valley_lines, jet_estimate_normals
# k = 18 on the same cloud) with each N in its own process, so that every peak_rss_MiB is the peak of that N
# alone even where /proc/self/clear_refs cannot reset the counter.
#
#   benchmarks/Ridge_valley_3/run_detect_benchmarks.sh [BINARY] [extra options of the binary...]
#   SIZES="10000 100000" REPEAT=3 benchmarks/Ridge_valley_3/run_detect_benchmarks.sh
#
# BINARY defaults to build-bench/benchmarks/Ridge_valley_3/bench_detect_ridge_valley_points (relative to the
# repository root). Output: the machine-readable lines on stdout (comments start with '#').
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$root/build-bench/benchmarks/Ridge_valley_3/bench_detect_ridge_valley_points
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then bin=$1; shift; fi  # a first argument not starting with '-'
[ -x "$bin" ] || { echo "no benchmark binary at $bin: build with -DRIDGE_VALLEY_3_BUILD_BENCHMARKS=ON" >&2; exit 1; }
sizes=${SIZES:-10000 100000 1000000}
repeat=${REPEAT:-1}
echo "# $(date -u +%Y-%m-%dT%H:%M:%SZ) $(nproc) cores, $(uname -sr)"
for n in $sizes; do
  "$bin" --n "$n" --repeat "$repeat" "$@"
done
