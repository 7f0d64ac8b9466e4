#!/usr/bin/env bash
# clang-format on the lines, and clang-tidy on the library files, that the change under test touches: against the
# merge base with main when there is one, else against the last commit's parent. A clone with neither (a shallow
# clone of one commit) has nothing to compare against: the check says so and passes, rather than judging every
# file of the tree by rules older code was not written to. BASE=<commit> sets the comparison point by hand.
# usage: bash scripts/check_style.sh [BUILD_DIR]   (BUILD_DIR's compile_commands.json for clang-tidy; default build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
base=${BASE:-}
if [[ -z $base ]]; then
  for ref in main origin/main; do
    git rev-parse -q --verify "$ref^{commit}" >/dev/null || continue
    candidate=$(git merge-base "$ref" HEAD 2>/dev/null || true)
    if [[ -n $candidate && $candidate != "$(git rev-parse HEAD)" ]]; then base=$candidate; break; fi
  done
fi
if [[ -z $base ]] && git rev-parse -q --verify HEAD^ >/dev/null; then base=$(git rev-parse HEAD^); fi
if [[ -z $base ]]; then
  echo "check_style: no merge base and no parent commit (a shallow clone?): nothing to compare, skipped"
  exit 0
fi
mapfile -t files < <(git diff --name-only --diff-filter=AMR "$base" -- '*.cpp' '*.hpp' | grep -E '^(src|include|apps|test|python/src|bench)/' || true)
echo "check_style: ${#files[@]} changed C++ files against $(git rev-parse --short "$base")"
((${#files[@]} > 0)) || exit 0
status=0
format=$(git clang-format-14 --binary clang-format-14 --diff --extensions cpp,hpp "$base" -- "${files[@]}" || true)
if [[ -n $format && $format != *"no modified files to format"* && $format != *"did not modify any files"* ]]; then
  echo "$format"
  echo "check_style: the changed lines above are not clang-format-14's (.clang-format); run git clang-format-14 $base" >&2
  status=1
fi
if [[ -f $build/compile_commands.json ]]; then
  for file in "${files[@]}"; do
    [[ $file == *.cpp && $file == src/* ]] || continue
    clang-tidy-14 -p "$build" --quiet "$file" 2>/dev/null || { echo "check_style: clang-tidy-14 fails $file" >&2; status=1; }
  done
else
  echo "check_style: no $build/compile_commands.json: clang-tidy skipped" >&2
fi
exit $status
