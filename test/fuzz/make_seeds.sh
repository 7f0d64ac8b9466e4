#!/usr/bin/env bash
# Generates the fuzzers' seed corpora from the project's own fixtures and commands (nothing large is kept in git):
#   test/fuzz/make_seeds.sh BUILD_DIR OUT_DIR      -> OUT_DIR/<target>/...
# text_log: slices of data/mpu6050_6axis_30s_200hz.csv in its delimiters and time units, an imu-synth log;
# mat: small v4 and v5 files (written here by their format specs) holding a 3x40 matrix;
# manifest, placement_results: placement-compare --demo's manifest and results.json;
# noise_fit, kalman_tuning: allan-variance --fit JSON of a short imu-synth log; plant: data/plants/*.json;
# positions: data/thesis/positions.json;
# mcap, ulog, ros2_sqlite, ros1_bag, compressed_text: 20-message logs from test/io/recorded/make_logs.py.
set -euo pipefail
build=${1:?usage: make_seeds.sh BUILD_DIR OUT_DIR}
out=${2:?usage: make_seeds.sh BUILD_DIR OUT_DIR}
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$build/bin
mkdir -p "$out"/{text_log,mat,manifest,noise_fit,placement_results,plant,kalman_tuning,positions}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

csv=$root/data/mpu6050_6axis_30s_200hz.csv
head -n 60 "$csv" >"$out/text_log/mpu6050.csv"
head -n 60 "$csv" | tr ',' '\t' >"$out/text_log/mpu6050.tsv"
head -n 60 "$csv" | tr ',' ';' >"$out/text_log/mpu6050-semicolon.csv"
head -n 60 "$csv" | tr ',' ' ' >"$out/text_log/mpu6050-spaces.txt"
{ echo "#timestamp [ns],gx [rad/s],gy [rad/s]"; for i in $(seq 0 40); do echo "$((1403636579758555392 + i * 5000000)),0.0$((i % 7)),-0.0$((i % 5))"; done; } \
  >"$out/text_log/euroc-ns.csv"
{ echo "time_ms,gx"; for i in $(seq 0 40); do echo "$((i * 10)),$((i % 9)).5"; done; } >"$out/text_log/time-ms.csv"
"$bin/imu-synth" --preset mpu6050-6axis --rate 100 --duration 2 --seed 3 --quiet -o "$work/synth.csv"
head -n 80 "$work/synth.csv" >"$out/text_log/imu-synth.csv"
{ echo 't,"c,d","a""b",note'; for i in $(seq 0 40); do echo "\"0.$((i + 10))\",$((i % 9)),-$((i % 4)),\"x, \"\"y\"\"\""; done; } \
  >"$out/text_log/rfc4180-quoted.csv"

python3 - "$out/mat" <<'PY'
# MAT-File Format (MathWorks): v4 = per matrix a 20-byte header (MOPT type, rows, cols, imagf, name length), the
# name with its NUL, the data column-major; v5 = a 128-byte header, then miMATRIX elements (tag, array flags,
# dimensions, name, real part), each sub-element padded to 8 bytes.
import math, struct, sys
out = sys.argv[1]
rows, cols = 3, 40
data = [math.sin(0.1 * (r + 1) * c) for c in range(cols) for r in range(rows)]
def v4(name, big):
    e = ">" if big else "<"
    return struct.pack(e + "5i", 1000 if big else 0, rows, cols, 0, len(name) + 1) + name + b"\0" + struct.pack(e + "%dd" % len(data), *data)
open(out + "/v4-little.mat", "wb").write(v4(b"GyroData", False))
open(out + "/v4-big.mat", "wb").write(v4(b"GyroData", True))
open(out + "/v4-two.mat", "wb").write(v4(b"GyroData", False) + v4(b"time", False))
def pad(b): return b + b"\0" * (-len(b) % 8)
def element(kind, payload): return struct.pack("<II", kind, len(payload)) + pad(payload)
name = b"GyroData"
matrix = (element(6, struct.pack("<II", 6, 0)) + element(5, struct.pack("<ii", rows, cols)) + element(1, name)
          + element(9, struct.pack("<%dd" % len(data), *data)))
header = b"MATLAB 5.0 MAT-file, written by imutk make_seeds.sh".ljust(116, b" ") + b"\0" * 8 + struct.pack("<H", 0x0100) + b"IM"
open(out + "/v5-double.mat", "wb").write(header + struct.pack("<II", 14, len(matrix)) + matrix)
import zlib  # the same variable as a miCOMPRESSED element, whose inflated sizes the check walks (issue 21)
inflated = zlib.compress(struct.pack("<II", 14, len(matrix)) + matrix)
open(out + "/v5-compressed.mat", "wb").write(header + struct.pack("<II", 15, len(inflated)) + inflated)
PY

"$bin/placement-compare" --demo -o "$work/demo" --quiet >/dev/null
cp "$work/demo/results.json" "$out/placement_results/demo-results.json"
find "$work/demo" -name '*.json' ! -name results.json -exec cp {} "$out/manifest/" \; || true
python3 - "$work/demo/results.json" "$out/placement_results/small-results.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
json.dump({"confidence": doc.get("confidence", 0.95),
           "groups": [{k: g[k] for k in ("position", "motor", "label", "pooled_std", "pooled_std_ci") if k in g}
                      for g in doc["groups"][:2]]}, open(sys.argv[2], "w"))
PY
cat >"$out/manifest/minimal.json" <<'JSON'
{"name": "seed", "source": "make_seeds.sh", "signal": {"name": "angle", "units": "deg"},
 "groups": [{"position": "A", "motor": "enabled", "label": "top",
             "recordings": [{"file": "a.csv", "value_column": "angle", "rate_hz": 50},
                            {"file": "b.mat", "variable": "v", "layout": "rows:time,value"}],
             "published": {"std": 0.42, "mean": 44.00}}]}
JSON

"$bin/imu-synth" --preset mpu6050-6axis --rate 100 --duration 60 --seed 5 --quiet -o "$work/fit.csv"
"$bin/allan-variance" "$work/fit.csv" --columns gx,ax --fit --quiet --format json -o "$out/noise_fit/fit.json"
cp "$out/noise_fit/fit.json" "$out/kalman_tuning/fit.json"
cp "$root"/data/plants/*.json "$out/plant/"
cp "$root"/data/thesis/positions.json "$out/positions/"

# Recorded-message logs (issue 11), 20 messages each, from the real writers (test/io/recorded/make_logs.py; MCAP
# through @mcap/core when the test fixtures' npm packages are installed under BUILD_DIR/test-data-tools).
mkdir -p "$out"/{mcap,ulog,ros2_sqlite,ros1_bag,compressed_text}
/usr/bin/python3 "$root/test/io/recorded/make_logs.py" "$work/recorded" --samples 20
cp "$work"/recorded/imu*.ulg "$out/ulog/"
cp "$work"/recorded/imu*.db3 "$out/ros2_sqlite/"
cp "$work"/recorded/imu*.bag "$out/ros1_bag/"
cp "$work"/recorded/imu.csv.gz "$work"/recorded/imu.csv.zst "$out/compressed_text/"
if [[ -d $build/test-data-tools/node_modules/@mcap/core ]]; then
  for input in "$work"/recorded/*_mcap_input.bin; do
    node "$root/test/io/recorded/write_mcap.cjs" "$build/test-data-tools/node_modules" "$input" "${input%_mcap_input.bin}"
  done
  cp "$work"/recorded/*.mcap "$out/mcap/"
else
  cp "$root"/test/fuzz/regressions/mcap/*.mcap "$out/mcap/"
fi
echo "make_seeds: $(find "$out" -type f | wc -l) seeds in $out"
