#!/usr/bin/env bash
# A placement study that is not the founding one, generated with imu-synth, and its report:
#   scripts/example-study.sh [BUILD_DIR] [REPORT_DIR]
# Three IMU placements on a quadcopter frame (centre plate, arm, battery tray), each measured with two mounts
# (foam, screw), three 60 s recordings of the yaw gyro at 200 Hz per group, motors running at hover. Vibration
# reaches the gyro as white noise and a Gauss-Markov term whose size depends on the placement and the mount. One
# recording has a dropped-bit spike at sample 4000, so the data-quality check has something to find.
set -euo pipefail
build=${1:-build}
report=${2:-reports/example-study}
data="$build/example-study"
mkdir -p "$data"
synth="$build/bin/imu-synth"

# placement  x y z [m]          description                          white[foam] white[screw] gm[foam] gm[screw]
placements=(
  "centre|0.0, 0.0, 0.015|on the centre plate, over the frame's centre|0.0040|0.0060|0.010|0.020"
  "arm|0.11, 0.0, 0.005|on the front-left arm, 4 cm from the rotor hub|0.0070|0.0160|0.030|0.080"
  "tray|-0.02, 0.0, -0.03|under the battery tray|0.0045|0.0080|0.012|0.030"
)
groups=""
seed=1
for entry in "${placements[@]}"; do
  IFS='|' read -r name position description white_foam white_screw gm_foam gm_screw <<<"$entry"
  for mount in foam screw; do
    if [[ $mount == foam ]]; then white=$white_foam gm=$gm_foam; else white=$white_screw gm=$gm_screw; fi
    recordings=""
    for k in 1 2 3; do
      file="${name}_${mount}_${k}.csv"
      # Each recording's vibration a little different (battery charge, props): +-10 % on the terms.
      scale=$(awk -v s="$seed" 'BEGIN { srand(s); printf "%.3f", 0.9 + 0.2 * rand() }')
      w=$(awk -v a="$white" -v s="$scale" 'BEGIN { printf "%.6g", a * s }')
      g=$(awk -v a="$gm" -v s="$scale" 'BEGIN { printf "%.6g", a * s }')
      "$synth" -q --rate 200 --duration 60s --seed "$seed" --decimals 6 \
        --channel "gz:units=deg/s,bias=0.05,white=$w,gm_sigma=$g,gm_tau=0.05" -o "$data/$file"
      seed=$((seed + 1))
      recordings+="${recordings:+, }{\"file\": \"$file\", \"time_column\": \"time\", \"value_column\": \"gz\"}"
    done
    groups+="${groups:+,
    }{\"placement\": \"$name\", \"position\": [$position], \"description\": \"$description\",
     \"conditions\": {\"mount\": \"$mount\"}, \"recordings\": [$recordings]}"
  done
done
# The spike: one sample of arm/screw recording 2 replaced by a dropped-bit reading.
awk -F, 'NR == 4002 { $2 = -17.0 } { print }' OFS=, "$data/arm_screw_2.csv" >"$data/arm_screw_2.tmp"
mv "$data/arm_screw_2.tmp" "$data/arm_screw_2.csv"

cat >"$data/placements.json" <<JSON
{
  "name": "Quadcopter flight-controller IMU: placement and mount (synthetic example)",
  "source": "scripts/example-study.sh: imu-synth yaw-gyro logs, white noise plus Gauss-Markov vibration by placement and mount",
  "signal": {"name": "yaw rate", "units": "deg/s"},
  "groups": [
    $groups
  ]
}
JSON
"$build/bin/placement-compare" "$data/placements.json" -o "$report" -q
echo "wrote $report"
