#!/usr/bin/env bash
# The test suite again, built with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
# ccache: paths relative to the checkout, so that clones (CI) share hits, also for -g builds
export CCACHE_BASEDIR="$top" CCACHE_NOHASHDIR=1
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$top" -B "$top/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIDGE_VALLEY_3_SANITIZE=ON \
  -DBUILD_TESTING=ON -DRIDGE_VALLEY_3_BUILD_EXAMPLES=ON "${launcher[@]}" > "$top/build-asan.configure.log" 2>&1 \
  || { cat "$top/build-asan.configure.log"; exit 1; }
cmake --build "$top/build-asan" -j "$(nproc)"
echo "== sanitizer build: $SECONDS s"
cd "$top/build-asan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --output-on-failure -j "$(nproc)" --timeout 2400
echo "== sanitizer build and tests: $SECONDS s"
