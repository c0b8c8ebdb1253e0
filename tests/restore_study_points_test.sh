#!/usr/bin/env bash
# scripts/restore_study_points.sh on the study's own committed summaries, in an empty folder:
# every committed point becomes a finished point of its sweep (`--status`), a summary.json already
# in place is left byte for byte, and `hopperflow study --table-only` gives again, from the
# summaries alone, the committed fit (docs/study/period_fit.json) to 1e-9 relative.
# usage: tests/restore_study_points_test.sh HOPPERFLOW
set -euo pipefail
hf=${1:?usage: restore_study_points_test.sh HOPPERFLOW}
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d /tmp/hf_restore_points.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# A point that has its summary already: kept as it is.
mkdir -p runs/sweep_height/hopper.height=40
echo '{"sentinel": 1}' > runs/sweep_height/hopper.height=40/summary.json
out=$("$src/scripts/restore_study_points.sh" "$src/docs/study/points" "$src/configs/sweeps")
echo "$out"
[ "$(cat runs/sweep_height/hopper.height=40/summary.json)" = '{"sentinel": 1}' ] || fail "an existing summary.json was overwritten"
rm runs/sweep_height/hopper.height=40/summary.json
"$src/scripts/restore_study_points.sh" "$src/docs/study/points" "$src/configs/sweeps" > /dev/null

# Every committed point (and nothing else: not the extra probe summaries) is a finished point.
for f in "$src"/docs/study/points/*/*.json; do
  series=$(basename "$(dirname "$f")") point=$(basename "$f" .json)
  status=$("$hf" sweep "$src/configs/sweeps/$series.ini" --status)
  value=${point#*=}
  if [[ "$value" == *_* ]]; then  # e.g. contact.kn=1e5_probe_z40: another analysis of a point
    [ ! -e "runs/sweep_$series/$point" ] || fail "$series $point is not a point of the sweep, yet was restored"
    continue
  fi
  grep -Eq "= $value +finished" <<< "$status" || fail "$series $point not finished after the restore:"$'\n'"$status"
done

# The study step from the summaries alone: the committed fit again.
# (exit 1: not every point of the study is finished, which is the case while the study is partial.)
rc=0
"$hf" study "$src/configs/sweeps/study.ini" --table-only > study.log 2>&1 || rc=$?
[ "$rc" -le 1 ] && [ -f runs/study/period_fit.json ] || { cat study.log; fail "study --table-only exited $rc"; }
/usr/bin/python3 - "$src/docs/study/period_fit.json" runs/study/period_fit.json <<'PY'
import json, sys
committed, again = (json.load(open(p)) for p in sys.argv[1:])
for k in ("a", "b", "c", "se_a", "se_b", "se_c", "degrees_of_freedom"):
    x, y = committed[k], again[k]
    assert abs(x - y) <= 1e-9 * abs(x), f"{k}: committed {x}, from the summaries {y}"
assert len(committed["used"]) == len(again["used"]), (committed["used"], again["used"])
print("the committed fit follows from the committed summaries:", {k: again[k] for k in ("a", "b", "c")})
PY
