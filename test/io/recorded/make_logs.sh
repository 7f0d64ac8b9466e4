#!/usr/bin/env bash
# Generates the recorded-message test logs (see make_logs.py) into OUT with the real writers: rosbag (Debian's
# python3-rosbag) for ROS 1, @mcap/core from npm for MCAP, installed under TOOLS on first use.
# Without the npm packages the MCAP files are left out and their tests skip, except under CI=true, where this fails.
# Usage: make_logs.sh OUT TOOLS [SHARED_REAL_CSV]
set -euo pipefail
out=$1 tools=$2 real=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
stamp="$out/.complete"
inputs=("$here/make_logs.py" "$here/write_mcap.cjs" "$here/make_logs.sh")
if [[ -f $stamp ]] && ! [[ -n $(find "${inputs[@]}" -newer "$stamp") ]]; then exit 0; fi  # up to date
rm -rf "$out"
mkdir -p "$out"
/usr/bin/python3 "$here/make_logs.py" "$out"
if [[ -n $real && -f $real ]]; then
  # A real gyro recording (the EPFL log, first 20000 samples = 200 s) through the same writers.
  /usr/bin/python3 "$here/make_logs.py" "$out/real" --from-csv "$real" --max-rows 20000
fi

mcap_packages=(@mcap/core@2.2.2 @foxglove/wasm-zstd@1.0.1 lz4js@0.2.0)
if [[ ! -d $tools/node_modules/@mcap/core || ! -d $tools/node_modules/lz4js ]]; then
  if ! npm install --prefix "$tools" --no-audit --no-fund --loglevel=error "${mcap_packages[@]}" >&2; then
    if [[ ${CI:-} == true ]]; then
      echo "make_logs.sh: npm install of ${mcap_packages[*]} failed; CI needs the MCAP fixtures" >&2
      exit 1
    fi
    echo "make_logs.sh: WARNING: npm install failed; MCAP fixtures not written, their tests will skip" >&2
    touch "$stamp"
    exit 0
  fi
fi
while IFS= read -r -d '' input; do
  node "$here/write_mcap.cjs" "$tools/node_modules" "$input" "${input%_mcap_input.bin}"
  rm "$input"
done < <(find "$out" -name '*_mcap_input.bin' -print0)
touch "$stamp"
