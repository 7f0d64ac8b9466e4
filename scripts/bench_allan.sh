#!/usr/bin/env bash
# Whole-command benchmark: generates (imu-synth) a 12-hour, 200 Hz, 6-axis log and times
#   allan-variance LOG --taus octave --format json -o OUT
# with /usr/bin/time -v over a few runs (wall time, peak RSS), plus the command's own read/compute split.
#   and again with --fit (the default noise fit; target: adds at most 0.3 s).
# Targets on the project's 2-core machine, idle (issue 25): at most 0.7 s and 450 MB.
# Regression guard: the figures are divided by the ones recorded in the README (its "bench_allan:" marker).
# Baseline: bench/numpy_oadev.py on the same log, once (NUMPY=0 to skip), labelled as numpy-only.
# Usage: scripts/bench_allan.sh [LOG] [BUILD_DIR]    LOG: reused if it exists, else generated there
#        (default: a temporary folder, removed afterwards). RUNS=5 to change the number of runs.
set -euo pipefail
cd "$(dirname "$0")/.."
log=${1:-}
build=${2:-build}
runs=${RUNS:-3}
bin=$build/bin
for tool in imu-synth allan-variance; do
  [[ -x $bin/$tool ]] || { echo "bench_allan: $bin/$tool not built (cmake --build $build --target $tool)" >&2; exit 2; }
done
[[ -x /usr/bin/time ]] || { echo "bench_allan: /usr/bin/time is missing (apt-get install time)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
[[ -n $log ]] || log=$work/imu_12h_200hz_6axis.csv

if [[ ! -f $log ]]; then
  echo "generating $log (mpu6050-6axis preset, 12 h at 200 Hz, 6 decimals) ..."
  start=$(date +%s.%N)
  "$bin/imu-synth" --preset mpu6050-6axis --rate 200 --duration 12h --seed 1 --decimals 6 --quiet -o "$log"
  echo "  generated in $(echo "$(date +%s.%N) - $start" | bc) s"
fi
echo "log: $log ($(du -m "$log" | cut -f1) MB, $(($(wc -l <"$log") - 1)) rows)"

# Elapsed "h:mm:ss" or "m:ss.ss" to seconds.
to_seconds() { awk -F: '{ s = 0; for (i = 1; i <= NF; i++) s = s * 60 + $i; printf "%.3f", s }' <<<"$1"; }

walls=()
rss_max=0
for run in $(seq 1 "$runs"); do
  /usr/bin/time -v "$bin/allan-variance" "$log" --taus octave --format json --quiet -o "$work/out.json" \
    2>"$work/time.txt"
  wall=$(to_seconds "$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/time.txt")")
  rss_kb=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/time.txt")
  user=$(sed -n 's/.*User time (seconds): //p' "$work/time.txt")
  sys=$(sed -n 's/.*System time (seconds): //p' "$work/time.txt")
  split=$(python3 -c 'import json,sys; i=json.load(open(sys.argv[1]))["input"]; print("read %.3f s, compute %.3f s" % (i["read_s"], i["compute_s"]))' "$work/out.json")
  echo "run $run: wall $wall s, max RSS $((rss_kb / 1024)) MB, CPU user $user s + sys $sys s ($split)"
  walls+=("$wall")
  ((rss_kb > rss_max)) && rss_max=$rss_kb
done
sorted=$(printf '%s\n' "${walls[@]}" | sort -n)
best=$(head -1 <<<"$sorted")
median=$(sed -n "$(((runs + 1) / 2))p" <<<"$sorted")
echo
echo "summary over $runs runs: best $best s, median $median s, peak RSS $((rss_max / 1024)) MB (targets: <= 0.7 s, <= 450 MB)"
# The README's recorded figures: <!-- bench_allan: best_s=B median_s=M rss_mb=R load=L -->
recorded=$(grep -o 'bench_allan: best_s=[0-9.]* median_s=[0-9.]* rss_mb=[0-9]*' README.md | head -1 || true)
if [[ -n $recorded ]]; then
  read -r rec_best rec_median rec_rss < <(sed 's/.*best_s=\([0-9.]*\) median_s=\([0-9.]*\) rss_mb=\([0-9]*\)/\1 \2 \3/' <<<"$recorded")
  echo "ratio to the README's figures (best $rec_best s, median $rec_median s, $rec_rss MB): best $(echo "scale=2; $best / $rec_best" | bc)x, median $(echo "scale=2; $median / $rec_median" | bc)x, RSS $(echo "scale=2; $rss_max / 1024 / $rec_rss" | bc)x (above 1: slower or larger, or a loaded machine)"
else
  echo "ratio to the README's figures: no 'bench_allan:' marker in README.md"
fi
python3 - "$work/out.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
i = d["input"]
points = sum(len(r["points"]) for r in d["results"])
print(f"input: {i['samples']} samples x {len(d['results'])} channels at {i['rate_hz']:.6g} Hz; {points} OADEV points")
PY
# The default noise fit (issue 25 target: adds at most 0.3 s): the same command with --fit, compute time compared.
fit_computes=()
for run in $(seq 1 "$runs"); do
  "$bin/allan-variance" "$log" --taus octave --format json --quiet --fit -o "$work/fit.json" 2>/dev/null || true
  fit_computes+=("$(python3 -c 'import json,sys; print("%.3f" % json.load(open(sys.argv[1]))["input"]["compute_s"])' "$work/fit.json")")
done
plain_compute=$(python3 -c 'import json,sys; print("%.3f" % json.load(open(sys.argv[1]))["input"]["compute_s"])' "$work/out.json")
echo "with --fit (default terms): compute ${fit_computes[*]} s vs ${plain_compute} s without (last plain run)"
if [[ ${NUMPY:-1} != 0 ]]; then
  python=$(cat "$build/python/interpreter.txt" 2>/dev/null || echo python3)
  if "$python" -c 'import numpy' 2>/dev/null; then
    /usr/bin/time -f '%e %M' -o "$work/numpy_time.txt" "$python" bench/numpy_oadev.py "$log" 2>/dev/null >"$work/numpy.txt"
    read -r numpy_wall numpy_kb <"$work/numpy_time.txt"
    echo "baseline (numpy only, no bounds or noise identification; pandas + AllanTools are not installable here): $(cat "$work/numpy.txt"); wall $numpy_wall s, peak RSS $((numpy_kb / 1024)) MB; the command's best is $(echo "scale=1; $numpy_wall / $best" | bc)x faster"
  else
    echo "baseline: skipped ($python has no numpy)"
  fi
fi
echo "machine: $(nproc) cores, load average now: $(cut -d' ' -f1-3 /proc/loadavg) (other work on the machine inflates wall times)"
lscpu | head -n 12
