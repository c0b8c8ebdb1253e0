#!/usr/bin/env bash
# What the window's output costs: the reference hopper discharged from the flowing peer packing
# (../shared/peers/lammps/flowing_50k.csv, 0.8 time units after the opening) for DURATION time
# units at the study's dt 1e-5, the whole segment inside the observation window, with
#   frames:  a full frame every output.interval (0.002), as the study's runs wrote them;
#   insitu:  the in-situ Eulerian record every 0.002 instead (output.eulerian = on);
#   none:    nothing in the window (the discharge record only),
# alternated REPEATS times in one session. Prints each run's discharge wall time and run.h5
# size, the medians, the cost of each output over `none`, and the bytes per sample.
# usage: scripts/bench_output_cost.sh [DURATION=0.2] [REPEATS=3]   (env PEER=path/to/peers/lammps)
set -euo pipefail
cd "$(dirname "$0")/.."
duration=${1:-0.2}
repeats=${2:-3}
peer=$(realpath "${PEER:-../shared/peers/lammps}")
[ -f "$peer/flowing_50k.csv" ] || { echo "no peer packing in $peer (set PEER=...)" >&2; exit 2; }
[ -x build/hopperflow ] || scripts/build.sh hopperflow
work=$(mktemp -d /tmp/hf_output_cost.XXXXXX)
declare -A sets=(
  [frames]="--set output.eulerian=off --set output.window_frames=on"
  [insitu]="--set output.eulerian=on"
  [none]="--set output.eulerian=off --set output.window_frames=off"
)
for r in $(seq "$repeats"); do
  for mode in frames insitu none; do
    # shellcheck disable=SC2086
    build/hopperflow run configs/reference.ini --quiet --out "$work/${mode}_$r" \
      --set sample.source="$peer/flowing_50k.csv" --set hopper.height=100 --set time.duration="$duration" \
      --set output.window_start=0 --set output.window_end="$duration" --set output.coarse_interval="$duration" \
      --set output.checkpoint_interval=1000 ${sets[$mode]} > "$work/${mode}_$r.out" 2>&1
    t=$(grep -m1 -o "discharge: [0-9]* steps in [0-9.e+]* s" "$work/${mode}_$r/run.log" | awk '{print $5}')
    size=$(stat -c %s "$work/${mode}_$r/run.h5")
    echo "$mode $r $t $size" | tee -a "$work/times.txt"
    rm -f "$work/${mode}_$r/run.h5"  # keep the disk free; the size is recorded
  done
done
python3 - "$work/times.txt" "$duration" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
duration = float(sys.argv[2])
samples = round(duration / 0.002) + 1
med = {m: statistics.median(float(r[2]) for r in rows if r[0] == m) for m in ("frames", "insitu", "none")}
size = {m: statistics.median(int(r[3]) for r in rows if r[0] == m) for m in ("frames", "insitu", "none")}
for m in ("frames", "insitu", "none"):
    print(f"{m:7s} median {med[m]:8.1f} s   run.h5 {size[m] / 1e6:8.1f} MB")
for m in ("frames", "insitu"):
    print(f"{m:7s} costs {100 * (med[m] / med['none'] - 1):+.1f} % of the run without window output; "
          f"{(size[m] - size['none']) / samples / 1e3:.1f} kB per sample ({samples} samples)")
PY
echo "logs in $work"
