#!/usr/bin/env bash
# README command 2: installs what is missing, builds everything and runs every test with ctest (Release),
# builds the manual (Doxygen: any warning fails), then replays the fuzz targets' kept inputs built with
# AddressSanitizer + UndefinedBehaviorSanitizer.
#   run_tests.sh          that (about 20 minutes from cold on 2 cores; CI runs this)
#   run_tests.sh --full   also the package's tests under the sanitizers and a fixed-seed fuzzing run of
#                         each libFuzzer target (clang): about 60 minutes more, before a release
# Prints the time of each phase (build and test apart) and the total at the end.
set -euo pipefail
full=0
case "${1:-}" in
  --full) full=1 ;;
  "") ;;
  *) echo "usage: run_tests.sh [--full]" >&2; exit 2 ;;
esac
top="$(cd "$(dirname "$0")/.." && pwd)"
phases=()
phase() {  # phase NAME COMMAND...: runs COMMAND and records its wall time
  local name=$1 start=$SECONDS
  shift
  "$@"
  phases+=("$name $((SECONDS - start)) s")
}
phase install bash "$top/scripts/install_dependencies.sh"
phase configure bash "$top/scripts/configure.sh" -DBUILD_TESTING=ON -DRIDGE_VALLEY_3_BUILD_EXAMPLES=ON \
  -DRIDGE_VALLEY_3_BUILD_DOC=ON
phase build cmake --build "$top/build" -j "$(nproc)"
phase test bash -c "cd '$top/build' && ctest --output-on-failure -j $(nproc) --timeout 1500"
phase doc cmake --build "$top/build" --target doc
if [ "$full" -eq 0 ]; then
  phase sanitizers bash "$top/scripts/run_sanitizer_tests.sh"
else
  phase sanitizers bash "$top/scripts/run_sanitizer_tests.sh" --unit-tests
  # the libFuzzer targets (clang): replay of the kept crash inputs and the seeds, then a fixed-seed run
  # of a fixed number of inputs per target (about a minute each here), so that the answer does not hang
  # on the luck of a random seed; random campaigns are run apart (scripts/run_fuzzers.sh without RV3_FUZZ_SEED)
  phase fuzzers env RV3_FUZZ_SEED="${RV3_FUZZ_SEED:-1}" RV3_FUZZ_RUNS="${RV3_FUZZ_RUNS:-read_point_cloud=200000 pipeline=3000}" \
    RV3_FUZZ_SECONDS="${RV3_FUZZ_SECONDS:-600}" bash "$top/scripts/run_fuzzers.sh"
fi
echo "== run_tests.sh: every test passed; times: ${phases[*]}; total $SECONDS s"
