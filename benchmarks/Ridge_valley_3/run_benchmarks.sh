#!/usr/bin/env bash
# Runs the performance benchmark with each N in its own process, so that every peak_rss_MiB is the
# peak of that N alone even where /proc/self/clear_refs cannot reset the counter.
#
#   benchmarks/Ridge_valley_3/run_benchmarks.sh [BINARY] [extra options of the binary...]
#   SIZES="10000 100000" REPEAT=5 benchmarks/Ridge_valley_3/run_benchmarks.sh
#
# BINARY defaults to build-bench/benchmarks/Ridge_valley_3/bench_estimate_mls_curvature (relative to the
# repository root). Output: the machine-readable lines on stdout (comments start with '#').
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$root/build-bench/benchmarks/Ridge_valley_3/bench_estimate_mls_curvature
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then bin=$1; shift; fi  # a first argument not starting with '-'
[ -x "$bin" ] || { echo "no benchmark binary at $bin: build with -DRIDGE_VALLEY_3_BUILD_BENCHMARKS=ON" >&2; exit 1; }
sizes=${SIZES:-10000 100000 1000000}
repeat=${REPEAT:-3}
echo "# $(date -u +%Y-%m-%dT%H:%M:%SZ) $(nproc) cores, $(uname -sr)"
for n in $sizes; do
  "$bin" --n "$n" --repeat "$repeat" "$@"
done
