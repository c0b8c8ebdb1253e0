#!/usr/bin/env bash
# hopperflow side by side with LAMMPS (the peer of ../shared/peers/lammps) on one system:
# the reference hopper (L = 10, 70 degrees, drawn to z = 100, outlet open, removal below
# z = -10) discharged from the same packing 0.8 time units after the opening, for the same
# number of steps at dt 1e-5, both on 2 cores, alternating, in one session.
# Prints one line per run and the medians; grain-steps/s = initial grains x steps / wall time.
# usage: scripts/bench_vs_lammps.sh [STEPS=10000] [REPEATS=3]   (env PEER=path/to/peers/lammps)
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-10000}
repeats=${2:-3}
peer=$(realpath "${PEER:-../shared/peers/lammps}")
[ -f "$peer/flowing_50k.csv" ] || { echo "no peer packing in $peer (set PEER=...)" >&2; exit 2; }
command -v lmp >/dev/null || { echo "LAMMPS (Debian package lammps) is not installed: apt-get install lammps" >&2; exit 2; }
[ -x build/hopperflow ] || scripts/build.sh
work=$(mktemp -d /tmp/hf_vs_lammps.XXXXXX)
duration=$(python3 -c "print($steps * 1e-5)")
n0=$(($(wc -l < "$peer/flowing_50k.csv") - 1))
lammps_rates=() hf_rates=()
for r in $(seq "$repeats"); do
  (cd "$work" && mpirun --allow-run-as-root --oversubscribe -np 2 lmp -in "$peer/in.bench" \
     -var data "$peer/flowing_50k.data" -var ntime "$steps" -log "lammps_$r.log" -screen none)
  t=$(grep -m1 "^Loop time of" "$work/lammps_$r.log" | awk '{print $4}')
  lammps_rates+=("$(python3 -c "print($n0 * $steps / $t)")")
  build/hopperflow run configs/reference.ini --quiet --out "$work/hf_$r" \
    --set sample.source="$peer/flowing_50k.csv" --set hopper.height=100 --set time.duration="$duration" \
    --set output.window_start=0 --set output.window_end=0 --set output.eulerian=off --set run.threads=2 > "$work/hf_$r.out" 2>&1
  t=$(grep -m1 -o "discharge: [0-9]* steps in [0-9.e+]* s" "$work/hf_$r/run.log" | awk '{print $5}')
  hf_rates+=("$(python3 -c "print($n0 * $steps / $t)")")
  echo "repeat $r: LAMMPS ${lammps_rates[-1]}  hopperflow ${hf_rates[-1]}  grain-steps/s"
done
python3 - "${lammps_rates[*]}" "${hf_rates[*]}" <<'PY'
import statistics, sys
l = [float(x) for x in sys.argv[1].split()]
h = [float(x) for x in sys.argv[2].split()]
ml, mh = statistics.median(l), statistics.median(h)
print(f"median LAMMPS (2 MPI ranks): {ml/1e6:.2f} M grain-steps/s")
print(f"median hopperflow (2 threads): {mh/1e6:.2f} M grain-steps/s")
print(f"ratio hopperflow / LAMMPS: {mh/ml:.2f}")
PY
echo "logs in $work"
