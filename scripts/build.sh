#!/usr/bin/env bash
# Installs what is missing, then configures and builds the project (Release) into build/.
# Where ccache is on the machine it serves as the compiler launcher (paths relative to the project, so clones in
# other folders share its cache); the build is the same without it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
launcher=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR=$PWD
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DIMUTK_WERROR=ON "${launcher[@]}" >/dev/null
cmake --build build -j "$(nproc)"
