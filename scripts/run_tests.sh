#!/usr/bin/env bash
# README command 2: installs what is missing, builds everything and runs every test with ctest,
# then the same tests built with AddressSanitizer + UndefinedBehaviorSanitizer, then the fuzzers.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
bash "$top/scripts/install_dependencies.sh"
bash "$top/scripts/configure.sh" -DBUILD_TESTING=ON -DRIDGE_VALLEY_3_BUILD_EXAMPLES=ON
cmake --build "$top/build" -j "$(nproc)"
(cd "$top/build" && ctest --output-on-failure -j "$(nproc)" --timeout 1500)
bash "$top/scripts/run_sanitizer_tests.sh"
# the libFuzzer targets (clang): replay of the kept crash inputs and the seeds, then a fixed-seed run
# of a fixed number of inputs per target (about a minute each here), so that the answer does not hang
# on the luck of a random seed; random campaigns are run apart (scripts/run_fuzzers.sh without RV3_FUZZ_SEED)
RV3_FUZZ_SEED="${RV3_FUZZ_SEED:-1}" RV3_FUZZ_RUNS="${RV3_FUZZ_RUNS:-read_point_cloud=200000 pipeline=3000}" \
  RV3_FUZZ_SECONDS="${RV3_FUZZ_SECONDS:-600}" bash "$top/scripts/run_fuzzers.sh"
