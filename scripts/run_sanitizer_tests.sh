#!/usr/bin/env bash
# Builds in build-asan/ with AddressSanitizer + UndefinedBehaviorSanitizer and runs there:
#   run_sanitizer_tests.sh               the replay of the fuzz targets' regression inputs and seed corpus
#                                        (test/Ridge_valley_3/fuzz/, g++, a plain main(): the whole pipeline
#                                        in every mode, the bad parameters, the reader's bad files)
#   run_sanitizer_tests.sh --unit-tests  also the package's own tests (test/Ridge_valley_3, one executable
#                                        per public header): about 40 minutes more on 2 cores, mostly the
#                                        compile of their three kernels under the sanitizers
# The examples and the program run in the Release tests (scripts/run_tests.sh).
# -O1 with line tables only (-g1): stack traces keep file and line, the compiler writes far less.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
# ccache: paths relative to the checkout, so that clones (CI) share hits, also for -g builds
export CCACHE_BASEDIR="$top" CCACHE_NOHASHDIR=1
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
tests=(replay_fuzz_read_point_cloud replay_fuzz_pipeline)
case "${1:-}" in
  --unit-tests) tests+=(test_estimate_mls_curvature test_parameters test_detect_ridge_valley_points
                        test_extract_ridge_valley_lines test_enhance_features) ;;
  "") ;;
  *) echo "usage: run_sanitizer_tests.sh [--unit-tests]" >&2; exit 2 ;;
esac
cmake -S "$top" -B "$top/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DRIDGE_VALLEY_3_SANITIZE=ON -DBUILD_TESTING=ON -DRIDGE_VALLEY_3_BUILD_EXAMPLES=OFF -DRIDGE_VALLEY_3_BUILD_TOOLS=OFF \
  "${launcher[@]}" > "$top/build-asan.configure.log" 2>&1 || { cat "$top/build-asan.configure.log"; exit 1; }
cmake --build "$top/build-asan" -j "$(nproc)" --target "${tests[@]}"
echo "== sanitizer build: $SECONDS s"
cd "$top/build-asan"
regex="^($(IFS='|'; echo "${tests[*]}"))\$"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --output-on-failure -j "$(nproc)" --timeout 2400 -R "$regex"
echo "== sanitizer build and tests: $SECONDS s"
