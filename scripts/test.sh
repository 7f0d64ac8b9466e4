#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (CI runs exactly this: .ci/run). Then the same
# library and tests built once more with clang under AddressSanitizer + UndefinedBehaviorSanitizer (any report
# fails: -fno-sanitize-recover=undefined, halt_on_error) and libFuzzer coverage (-fsanitize=fuzzer-no-link), so
# that one build serves both the sanitizer suite and the fuzz targets, each of which then runs for FUZZ_SECONDS.
# (-Wno-pass-failed: instrumented loops cannot honour "omp simd"; clang says so, which -Werror would make fatal.)
# The Python module is left out of the sanitizer build: an ASan-instrumented extension cannot be loaded by an
# uninstrumented python3.
# SANITIZE=0 skips the second half (a quick local run); FUZZ_SECONDS=0 skips the fuzzing.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/build.sh
# Both suites run and print their closing lines whatever the first one gave; the script then fails if either did.
status=0
ctest --test-dir build --output-on-failure -j "$(nproc)" || status=$?
echo "test: release build and suite done in $(($(date +%s) - start)) s (ctest exit $status)"
# clang-format and clang-tidy on what this change touches (against the merge base, or the last commit).
bash scripts/check_style.sh build || status=1
# The Python API (python/, test/python/) with the interpreter its module was built for. pytest's exit 5 (no tests
# collected) is a failure here, not a pass.
if [[ -f build/python/interpreter.txt ]]; then
  pytest_status=0
  PYTHONPATH=$PWD/build/python "$(cat build/python/interpreter.txt)" -m pytest test/python -q -p no:cacheprovider \
    || pytest_status=$?
  if ((pytest_status == 5)); then echo "test: pytest collected no tests" >&2; fi
  echo "test: python suite done in $(($(date +%s) - start)) s (pytest exit $pytest_status)"
  ((pytest_status == 0)) || status=1
else
  echo "test: no Python module in build/ (IMUTK_PYTHON=OFF): the Python suite did not run" >&2
  status=1
fi
((status == 0)) || exit "$status"
[[ ${SANITIZE:-1} == 1 ]] || exit 0

sanitizers="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR=$PWD
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# Debug info names the sources relative to the checkout, so ccache (which hashes the remapped directory, not the
# working one) serves a clone at another path from the objects an earlier clone compiled.
sanitizers_debug="$sanitizers -fdebug-prefix-map=$PWD=."
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DIMUTK_WERROR=ON \
  -DIMUTK_BUILD_BENCHMARKS=OFF -DIMUTK_PYTHON=OFF -DIMUTK_FUZZ=ON -DCMAKE_CXX_FLAGS="$sanitizers_debug -fsanitize=fuzzer-no-link -Wno-pass-failed" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -fno-omit-frame-pointer" "${launcher[@]}" >/dev/null
cmake --build build-sanitize -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1
export LSAN_OPTIONS=suppressions=$PWD/test/sanitizer/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The whole suite, the statistical studies included (no test is filtered out here).
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" --timeout 900
echo "test: sanitizer build and suite done in $(($(date +%s) - start)) s"
if [[ ${FUZZ_SECONDS:-45} != 0 ]]; then
  # Every target, a fixed seed and 15 000 executions each (at most FUZZ_SECONDS): the same inputs on every CI run.
  FUZZ_RUNS=${FUZZ_RUNS:-15000} bash scripts/fuzz.sh build-sanitize "${FUZZ_SECONDS:-45}"
fi
echo "test: all done in $(($(date +%s) - start)) s"
