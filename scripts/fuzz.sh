#!/usr/bin/env bash
# Runs every libFuzzer target of a build configured with -DIMUTK_FUZZ=ON (scripts/test.sh makes one) for a fixed
# time each, from the seeds test/fuzz/make_seeds.sh generates plus the regression corpus, with each format's
# dictionary; prints per target the executions, coverage (cov: edges, ft: features) and corpus size.
# Usage: scripts/fuzz.sh BUILD_DIR [SECONDS_PER_TARGET] [TARGET...]   (default 30 s, every target built)
# The seed is fixed (FUZZ_SEED, default 1) so that CI's run retraces the session's verified run instead of a new
# random walk each time; set FUZZ_SEED=0 for libFuzzer's own time-based seed when fuzzing for longer. FUZZ_RUNS caps
# the executions (default: none), which with a fixed seed makes a run repeatable whatever the machine's speed.
# A crash, sanitizer report, leak, timeout (> 10 s for one input) or out-of-memory (> 2 GB) writes the input to
# BUILD_DIR/fuzz/artifacts/ and fails the script; add it to test/fuzz/regressions/<target>/ once fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: scripts/fuzz.sh BUILD_DIR [SECONDS] [TARGET...]}
seconds=${2:-30}
shift $(($# > 1 ? 2 : 1))
targets=("$@")
if ((${#targets[@]} == 0)); then  # every target the build has (imutk_add_fuzz_target in test/fuzz/CMakeLists.txt)
  for fuzzer in "$build"/bin/fuzz/fuzz_*; do [[ -x $fuzzer ]] && targets+=("${fuzzer##*/fuzz_}"); done
  ((${#targets[@]} > 0)) || { echo "fuzz: no fuzz targets in $build/bin/fuzz (configure with -DIMUTK_FUZZ=ON)" >&2; exit 2; }
fi
work=$build/fuzz
mkdir -p "$work/artifacts"
[[ -d $work/seeds ]] || bash test/fuzz/make_seeds.sh "$build" "$work/seeds" >/dev/null
mkdir -p "${targets[@]/#/$work/seeds/}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/test/sanitizer/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=0
printf '%-18s %10s %6s %8s %8s %7s %s\n' target executions time cov ft corpus result
for target in "${targets[@]}"; do
  fuzzer=$build/bin/fuzz/fuzz_$target
  [[ -x $fuzzer ]] || { echo "fuzz: $fuzzer not built (configure with -DIMUTK_FUZZ=ON)" >&2; exit 2; }
  corpus=$work/corpus/$target
  mkdir -p "$corpus"
  dict=()
  [[ -f $build/bin/fuzz/$target.dict ]] && dict=(-dict="$build/bin/fuzz/$target.dict")
  start=$(date +%s)
  status=0
  "$fuzzer" "${dict[@]}" -seed="${FUZZ_SEED:-1}" -runs="${FUZZ_RUNS:--1}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/$target-" \
    "$corpus" "$work/seeds/$target" "test/fuzz/regressions/$target" >"$work/$target.log" 2>&1 || status=$?
  elapsed=$(($(date +%s) - start))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$target.log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$work/$target.log" | tail -1 || true)
  cov=$(grep -o 'cov: [0-9]*' <<<"$last" | cut -d' ' -f2 || true)
  ft=$(grep -o 'ft: [0-9]*' <<<"$last" | cut -d' ' -f2 || true)
  size=$(find "$corpus" -type f | wc -l)
  result=ok
  if ((status != 0)); then
    result="FAILED (exit $status): $(grep -m1 -E 'ERROR|SUMMARY|runtime error|deadly signal' "$work/$target.log" || echo see "$work/$target.log")"
    failed=1
  fi
  printf '%-18s %10s %5ss %8s %8s %7s %s\n' "$target" "${runs:-?}" "$elapsed" "${cov:-?}" "${ft:-?}" "$size" "$result"
done
exit "$failed"
