#!/usr/bin/env bash
# The main job: installs what is missing, builds (Release), then runs the whole pipeline on data the project
# generates itself — a 1-hour 6-axis IMU log and its noise fit, a placement study shaped like the thesis's, its
# balance prediction on the thesis cube with that gyro (the thesis controller, which falls everywhere, and an LQR,
# which balances), the placement map, and Kalman constants per placement. Everything lands in reports/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh

bin=build/bin
out=reports/demo
work=build/demo
mkdir -p "$out" "$work"

echo "== 1. imu-synth + allan-variance: 1 h of a 6-axis MPU-6050-like IMU at 200 Hz, OADEV and IEEE 952 noise fit"
"$bin/imu-synth" --preset mpu6050-6axis --duration 1h --rate 200 --seed 7 -o "$work/imu.csv" --quiet
"$bin/allan-variance" "$work/imu.csv" --fit --quiet --format json -o "$out/allan.json" \
  --plot "$out/allan.svg" --kalibr "$out/imu.yaml"
"$bin/allan-variance" "$work/imu.csv" --columns gx,ax --fit --quiet --format table

echo "== 2. placement-compare: a synthetic 6 x 6 placement study (Table 4.1 levels) on the thesis cube with that gyro:"
echo "      the thesis controller and an LQR at 1 kHz per placement, and the map of where the IMU should go"
"$bin/placement-compare" --demo -o "$out" --quiet --simulate --sim-plant data/plants/thesis-text.json \
  --sim-gyro-noise "$out/allan.json:gx" --positions data/thesis/positions.json \
  --sim-controller thesis,lqr --sim-rate 50,1000 --map --map-grid 10x10 --map-runs 40 --map-duration 5
echo "   report: $out/report.html (and report.md, results.json)"

echo "== 3. qr-tune: Kalman constants per placement from the gyro fit and each group's pooled angle std"
"$bin/qr-tune" --placements "$out/results.json" --gyro-noise "$out/allan.json" --gyro-channel gx --rate 50 \
  --header "$out/kalman_tuning.h" --format table

echo "== 4. balance-sim: the thesis cube with its own controller, fed with each placement's noise"
"$bin/balance-sim" --plant data/plants/thesis-text.json --controller thesis --placements "$out/results.json" \
  --noise "$out/allan.json" --runs 100 --quiet --format table --plot "$out/balance-thesis.svg"

echo "Done: see $out/ (report.html, allan.svg, imu.yaml, kalman_tuning.h, balance-thesis.svg)."
