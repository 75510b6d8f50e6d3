#!/usr/bin/env bash
# Enhancement quality table (README "Enhancement quality"): builds bench_enhancement_quality in its own
# build directory if needed (Release, -DRIDGE_VALLEY_3_BUILD_BENCHMARKS=ON), runs it and keeps the output.
#
#   benchmarks/Ridge_valley_3/Quality/run_enhancement_quality.sh [options of the binary]
#     e.g. --inputs box --noise clean --methods input,sharpen,cad,bilateral --threads 1
#   BUILD_DIR=... (default build-quality), JOBS=... (default 2), OUT=... (default BUILD_DIR/enhancement_quality.txt)
#   NO_BUILD=1 to run the existing binary as it is.
# fandisk.off comes from CGAL's data set (scripts/fetch_cgal_data.sh puts it in data/cgal/).
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=${BUILD_DIR:-$root/build-quality}
out=${OUT:-$build/enhancement_quality.txt}
if [ -z "${NO_BUILD:-}" ]; then
  if [ ! -f "$build/CMakeCache.txt" ]; then
    launcher=()
    command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DRIDGE_VALLEY_3_BUILD_BENCHMARKS=ON \
      -DRIDGE_VALLEY_3_BUILD_EXAMPLES=OFF -DBUILD_TESTING=OFF "${launcher[@]}" >/dev/null
  fi
  cmake --build "$build" --target bench_enhancement_quality -j "${JOBS:-2}" >/dev/null  # rebuilds only what changed
fi
bin=$build/benchmarks/Ridge_valley_3/bench_enhancement_quality
[ -x "$bin" ] || { echo "no binary at $bin" >&2; exit 1; }
{
  # the state of the package the binary was built from (when this script built it): commit, and a
  # digest of include/ that tells runs on uncommitted work apart
  digest=$(cd "$root" && find include -name '*.h' -print0 | sort -z | xargs -0 cat | sha1sum | cut -c1-10)
  echo "# $(date -u +%Y-%m-%dT%H:%MZ), commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')$(git -C "$root" diff --quiet -- include 2>/dev/null || echo ' + uncommitted changes under include/'), include/ digest $digest${NO_BUILD:+ (NO_BUILD: the binary may be older)}"
  echo "# $bin $*"
  start=$(date +%s)
  "$bin" "$@"
  echo "# wall time of the run: $(( $(date +%s) - start )) s"
} | tee "$out"
echo "# written to $out" >&2
