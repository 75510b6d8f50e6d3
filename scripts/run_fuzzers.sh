#!/usr/bin/env bash
# The libFuzzer targets of test/Ridge_valley_3/fuzz/, built with clang (AddressSanitizer +
# UndefinedBehaviorSanitizer) in build-fuzz/: replays the kept regression inputs and the seed corpus,
# then fuzzes each target for a bounded time on a copy of the corpus in build-fuzz/corpus/ (the
# committed corpus never grows). Exits non-zero on any finding and prints the file that reproduces it.
#
#   RV3_FUZZ_SECONDS   fuzzing time per target, in seconds (default 60; 0 = replay only)
#   RV3_FUZZ_TARGETS   the targets to run (default "read_point_cloud pipeline")
#   RV3_FUZZ_SEED      a fixed libFuzzer seed (default: a random one). With a seed, each target starts
#                      from the committed corpus alone (not the grown one of earlier runs) and, with
#                      RV3_FUZZ_RUNS, stops after a fixed number of inputs: nearly the same inputs on
#                      every run (not exactly: the reader's temporary file name holds the process id,
#                      and the compared strings steer some mutations; seed 1 added 1894 and 1927
#                      corpus inputs in two runs). The tests' command (scripts/run_tests.sh) runs so;
#                      random campaigns (no seed, longer times) are for looking for new bugs.
#   RV3_FUZZ_RUNS      inputs per target with a seed, e.g. "read_point_cloud=200000 pipeline=3000"
#                      (RV3_FUZZ_SECONDS still bounds the time)
#   RV3_FUZZ_CXXFLAGS  extra compiler flags, first (e.g. -I of a patched header to try a fix)
#
# Replay one input: build-fuzz/fuzz_<target> FILE (RV3_FUZZ_VERBOSE=1 says what each step did).
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${RV3_FUZZ_SECONDS:-60}"
targets="${RV3_FUZZ_TARGETS:-read_point_cloud pipeline}"
fuzz="$top/test/Ridge_valley_3/fuzz"
out="$top/build-fuzz"

# clang and its runtime libraries (libFuzzer, the sanitizers): the install script names them
bash "$top/scripts/install_dependencies.sh" --fuzz

# ccache: paths relative to the checkout, so that clones (CI) share hits, also for -g builds
export CCACHE_BASEDIR="$top" CCACHE_NOHASHDIR=1
launcher=()
command -v ccache >/dev/null && launcher=(ccache)
read -r -a extra_flags <<< "${RV3_FUZZ_CXXFLAGS:-}"
flags=("${extra_flags[@]}" -std=c++17 -O1 -gline-tables-only -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
includes=(-I"$top/include" -I"$top/tools/Ridge_valley_3/include" -I/usr/include/eigen3 -DCGAL_EIGEN3_ENABLED)
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" ASAN_OPTIONS="detect_leaks=1"
# the reader's target writes each input to a temporary file: left behind by a crash, kept here
export TMPDIR="$out/tmp"

mkdir -p "$out" "$TMPDIR"
# the pipeline's coverage is taken on the package's functions only (names with Ridge_valley_3 and the
# like, the target's own): tracing every comparison of Eigen and of the kd-tree made it 7 times slower;
# the sanitizers still check all code. The reader keeps full coverage: its logic is in CGAL's IO.
cat > "$out/coverage_pipeline.txt" <<'EOF'
src:*
fun:*Ridge_valley_3*
fun:*ridge_valley*
fun:*enhance_features*
fun:*augment_point_set*
fun:*_GLOBAL__N_1*
fun:LLVMFuzzerTestOneInput
EOF
for t in $targets; do
  [ -f "$fuzz/fuzz_$t.cpp" ] || { echo "run_fuzzers.sh: unknown target '$t'"; exit 2; }
  echo "== building fuzz_$t"
  coverage=()
  if [ "$t" = pipeline ]; then
    coverage=(-fsanitize-coverage-allowlist=build-fuzz/coverage_pipeline.txt)  # relative: the same hash in every clone
    export CCACHE_EXTRAFILES="$out/coverage_pipeline.txt"  # ccache does not hash the list otherwise
  fi
  # compile and link apart: ccache does not cache a command that links
  (cd "$top" && "${launcher[@]}" clang++ "${flags[@]}" "${coverage[@]}" "${includes[@]}" -c "$fuzz/fuzz_$t.cpp" -o "$out/fuzz_$t.o")
  unset CCACHE_EXTRAFILES
  clang++ "${flags[@]}" "$out/fuzz_$t.o" -o "$out/fuzz_$t" -lgmp -lmpfr
  echo "   built in $SECONDS s from the start"
done

failed=0
report() {  # report TARGET LOG ARTIFACTS_DIR WHAT
  echo "FINDING in fuzz_$1 ($4); log: $2"
  grep -E "FINDING|ERROR: |runtime error|SUMMARY" "$2" | head -n 5 || true
  for f in "$3"/* ; do [ -e "$f" ] && echo "  reproduce: $out/fuzz_$1 $f"; done
  failed=1
}

for t in $targets; do
  bin="$out/fuzz_$t"
  max_len=4096
  extra=()
  [ -f "$fuzz/$t.dict" ] && extra=(-dict="$fuzz/$t.dict")

  # regression inputs (crashes found before) and the seeds, each file once
  for set in regressions corpus; do
    dir="$fuzz/$set/$t"
    [ -d "$dir" ] || continue
    files=("$dir"/*)
    [ -e "${files[0]}" ] || continue
    echo "== replaying ${#files[@]} $set input(s) of fuzz_$t"
    mkdir -p "$out/replay/$t"
    for f in "${files[@]}"; do
      log="$out/replay/$t/$set-$(basename "$f").log"
      if ! "$bin" -timeout=10 -rss_limit_mb=2048 "$f" > "$log" 2>&1; then
        echo "FINDING in fuzz_$t: $set input $f fails; log: $log"
        grep -E "FINDING|ERROR: |runtime error|SUMMARY" "$log" | head -n 5 || true
        echo "  reproduce: $bin $f"
        failed=1
      fi
    done
  done

  [ "$seconds" -gt 0 ] || continue
  work="$out/corpus/$t"
  if [ -n "${RV3_FUZZ_SEED:-}" ]; then
    work="$out/corpus-seed/$t"
    rm -rf "$work"
    extra+=(-seed="$RV3_FUZZ_SEED")
    for r in ${RV3_FUZZ_RUNS:-}; do
      [ "${r%%=*}" = "$t" ] && extra+=(-runs="${r#*=}")
    done
  fi
  artifacts="$out/artifacts/$t/$(date +%Y%m%d-%H%M%S)"
  mkdir -p "$work" "$artifacts"
  cp -n "$fuzz/corpus/$t"/* "$work"/ 2>/dev/null || true
  log="$out/fuzz_$t.log"
  echo "== fuzzing fuzz_$t for $seconds s at most (corpus: $work${RV3_FUZZ_SEED:+, seed $RV3_FUZZ_SEED}) ${extra[*]}"
  if "$bin" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
       -artifact_prefix="$artifacts/" -print_final_stats=1 "${extra[@]}" "$work" > "$log" 2>&1; then
    grep -E "^stat::(number_of_executed_units|new_units_added)" "$log" | tr '\n' ' '
    echo
  else
    report "$t" "$log" "$artifacts" "fuzzing"
  fi
  rmdir "$artifacts" 2>/dev/null || true
done

echo "== done in $SECONDS s"
if [ "$failed" -ne 0 ]; then
  echo "run_fuzzers.sh: findings above; keep each minimised input in test/Ridge_valley_3/fuzz/regressions/<target>/"
  exit 1
fi
echo "run_fuzzers.sh: no finding"
