#!/usr/bin/env bash
# A kill campaign: a small hopper (fill, then a discharge with frames, the in-situ record and
# checkpoints written often) runs once uninterrupted; then N times, each killed with SIGKILL at a
# random moment of its wall time, resumed with --resume, and compared with the uninterrupted run,
# every frame, the discharge record, the in-situ record and the fill's packing, as bytes
# (scripts/same_run_output.py). Prints one line per kill and the table resumed / bitwise equal /
# lost; exits 1 unless every kill was resumed to the same bits.
# The moments are drawn from SEED, so a campaign can be repeated; where a kill landed (fill or
# discharge, inside a checkpoint write: its temporary file is left) is read from the files it left.
# usage: scripts/kill_campaign.sh [N=20] [SEED=1]   (env HOPPERFLOW=path/to/hopperflow; KEEP=1 keeps
# the folder, which is kept anyway when a kill was not resumed to the same bits)
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-20}
seed=${2:-1}
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "kill_campaign: N = '$n': accepted: a whole number >= 1" >&2; exit 2; }
[[ "$seed" =~ ^[0-9]+$ ]] || { echo "kill_campaign: SEED = '$seed': accepted: a whole number >= 0" >&2; exit 2; }
hf=$(realpath "${HOPPERFLOW:-build/hopperflow}")
[ -x "$hf" ] || { echo "kill_campaign: no executable $hf (scripts/build.sh hopperflow, or set HOPPERFLOW)" >&2; exit 2; }
compare=$(realpath scripts/same_run_output.py)
work=$(mktemp -d /tmp/hf_kill_campaign.XXXXXX)

# 400 grains in a cone L = 4, 60 degrees, H = 8: a fill of a few thousand steps, then 0.4 time
# units of discharge; frames every 0.005 in the window and in situ, checkpoints every 0.1, so that
# a good share of the kills land inside a write.
cat > "$work/run.ini" <<'EOF'
[sample]
grains = 400
distribution = uniform
cov_diameter = 0.3
seed = 7
[hopper]
outlet_diameter = 4
angle = 60
height = 8
removal_depth = 2
[contact]
kn = 1e4
kt = 1e4
damping_ratio = 0.3
friction = 0.3
wall_friction = 0.3
[time]
dt = 1e-4
duration = 0.4
[fill]
dt = 2e-4
damping = 3
ke_threshold = 1e-2
max_time = 20
[output]
interval = 0.005
coarse_interval = 0.05
window_start = 0.1
window_end = 0.3
discharge_interval = 0.01
checkpoint_interval = 0.1
precision = float64
eulerian = on
window_frames = on
[run]
threads = 1
EOF

start=$(date +%s.%N)
"$hf" run "$work/run.ini" --out "$work/uninterrupted" --quiet
wall=$(python3 -c "import time; print(time.time() - $start)")
echo "uninterrupted run: ${wall%.*}.$(printf '%.2s' "${wall#*.}") s of wall time ($work/uninterrupted)"

# The comparison must see a one-bit change in the last frame, or every "equal" below means nothing.
cp -r "$work/uninterrupted" "$work/one_bit_off"
/usr/bin/python3 - "$work/one_bit_off/run.h5" <<'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    p = f["frames"][sorted(f["frames"])[-1]]["position"]
    v = p[()]
    v.view(np.uint64)[0, 0] ^= np.uint64(1)
    p[...] = v
PY
if "$compare" "$work/uninterrupted" "$work/one_bit_off" > /dev/null; then
  echo "kill_campaign: same_run_output.py did not see a one-bit change; the campaign would prove nothing" >&2
  exit 1
fi
rm -rf "$work/one_bit_off"

moments=$(python3 -c "
import random
r = random.Random($seed)
print(' '.join(f'{r.uniform(0.02, 0.98) * $wall:.3f}' for _ in range($n)))")
kills=0 resumed=0 equal=0 lost=0 k=0
for at in $moments; do
  k=$((k + 1))
  out="$work/kill_$k"
  # A run faster than the uninterrupted one (the machine is shared) may end before its moment:
  # that trial starts over at half the moment, up to three times.
  for attempt in 1 2 3 4; do
    rm -rf "$out"
    "$hf" run "$work/run.ini" --out "$out" --quiet &
    pid=$!
    sleep "$at"
    if kill -KILL "$pid" 2>/dev/null; then
      wait "$pid" 2>/dev/null || true
      where=discharge
      [ -e "$out/fill.h5" ] || where=fill
      compgen -G "$out/*checkpoint.h5.tmp-*" >/dev/null && where="$where, inside a checkpoint write"
      kills=$((kills + 1))
      break
    fi
    wait "$pid" || true
    where="after the end: not a kill"
    at=$(python3 -c "print(f'{$at / 2:.3f}')")
  done
  if "$hf" run "$work/run.ini" --out "$out" --resume --quiet > "$out.resume.txt" 2>&1; then
    resumed=$((resumed + 1))
    if "$compare" "$work/uninterrupted" "$out" > "$out.compare.txt" 2>&1; then
      equal=$((equal + 1))
      verdict="resumed, bitwise equal"
    else
      verdict="resumed, DIFFERS: $(head -1 "$out.compare.txt")"
    fi
  else
    lost=$((lost + 1))
    verdict="LOST: resume failed: $(tail -1 "$out.resume.txt")"
  fi
  printf 'kill %2d at %6.3f s (%s): %s\n' "$k" "$at" "$where" "$verdict"
  [ "${KEEP:-0}" = 1 ] || [ "$verdict" != "resumed, bitwise equal" ] || rm -rf "$out"
done
echo
echo "| kills | resumed | bitwise equal | lost |"
echo "|---:|---:|---:|---:|"
echo "| $kills | $resumed | $equal | $lost |"
if [ "$kills" = "$n" ] && [ "$resumed" = "$n" ] && [ "$equal" = "$n" ]; then
  [ "${KEEP:-0}" = 1 ] || rm -rf "$work"
  exit 0
fi
echo "kept for inspection: $work"
exit 1
