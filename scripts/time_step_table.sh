#!/usr/bin/env bash
# What the study's dt buys (docs/VALIDATION.md "Time step"): the reference hopper discharged from
# its settled packing (configs/packings/reference_settled.h5) at each DT (default 1e-5 2e-5 5e-5)
# to t = 5, sampled in situ every 0.002 in the window 3..5, each analysed by the default
# `hopperflow analyze` (probe z = 40); prints one row per dt: period and maximum autocorrelation
# (with its noise band) of speed and coordination, onset heights, speed and coordination COV at
# the probe, discharge rate fitted over 1..5. About 60 min of 2 cores for dt 1e-5 alone.
# usage: scripts/time_step_table.sh OUT_DIR [DT ...]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: scripts/time_step_table.sh OUT_DIR [DT ...]}
shift
dts=("$@")
((${#dts[@]})) || dts=(1e-5 2e-5 5e-5)
[ -x build/hopperflow ] || scripts/build.sh hopperflow
mkdir -p "$out"
for dt in "${dts[@]}"; do
  run="$out/dt$dt"
  if [ ! -f "$run/summary.json" ]; then
    build/hopperflow run configs/reference.ini --out "$run" $([ -f "$run/run.checkpoint.h5" ] && echo --resume) \
      --set sample.source=configs/packings/reference_settled.h5 --set time.dt="$dt" --set time.duration=5 \
      --set output.window_start=3 --set output.window_end=5 --set output.eulerian=on --set output.coarse_interval=0.5
    build/hopperflow analyze "$run/run.h5" --discharge-fit-end 5 --quiet > "$run/findings.txt"
  fi
done
/usr/bin/python3 - "$out" "${dts[@]}" <<'PY'
import json, sys
out, dts = sys.argv[1], sys.argv[2:]
keys = ["period_velocity", "max_autocorrelation_velocity", "band_velocity", "period_coordination",
        "max_autocorrelation_coordination", "band_coordination", "onset_z_velocity", "onset_z_coordination",
        "velocity_cov", "coordination_cov", "discharge_rate"]
print("| dt | " + " | ".join(keys) + " |")
print("|---" * (len(keys) + 1) + "|")
for dt in dts:
    s = json.load(open(f"{out}/dt{dt}/summary.json"))
    cell = lambda v: "-" if v is None else (f"{v:.4g}" if isinstance(v, float) else str(v))
    print(f"| {dt} | " + " | ".join(cell(s.get(k)) for k in keys) + " |")
PY
