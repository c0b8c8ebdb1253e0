#!/usr/bin/env bash
# Puts the study points of an earlier session back where `hopperflow sweep` and `hopperflow study`
# look for them, from the summaries committed with the study
# (docs/study/points/<series>/<key>=<value>.json): each becomes
# <the series' out>/<key>=<value>/summary.json. The sweep then counts the point as
# finished (--resume skips it, --status says finished) and its table takes the row from that
# summary (12 significant digits, provenance.row_source = summary.json; its wall time from
# <key>=<value>.run.log where that was committed beside it, else NaN), so the
# study's table and fit cover every point run so far, though the gigabytes of runs are gone.
# A point that has a summary.json already is left as it is. Run from the folder the sweeps' `out`
# is relative to (the project root for configs/sweeps).
# usage: scripts/restore_study_points.sh [POINTS=docs/study/points] [SWEEPS=configs/sweeps]
set -euo pipefail
points=${1:-docs/study/points}
sweeps=${2:-configs/sweeps}
[ -d "$points" ] || { echo "restore_study_points: no folder $points (POINTS)" >&2; exit 2; }
[ -d "$sweeps" ] || { echo "restore_study_points: no folder $sweeps (SWEEPS)" >&2; exit 2; }
# A key of the [sweep] section of file $1 (one line each, as configs/sweeps/README.md has them).
read_key() {
  awk -v want="$2" '/^\[/{in_sweep = ($0 == "[sweep]")}
    in_sweep && $1 == want && $2 == "=" {sub(/^[^=]*=[ \t]*/, ""); print; exit}' "$1"
}
restored=0 kept=0
for sweep in "$sweeps"/*.ini; do
  series=$(basename "$sweep" .ini)
  [ -d "$points/$series" ] || continue
  key=$(read_key "$sweep" key) values=$(read_key "$sweep" values) out=$(read_key "$sweep" out)
  [ -n "$key" ] && [ -n "$values" ] && [ -n "$out" ] || { echo "restore_study_points: $sweep: no key, values or out in [sweep]" >&2; exit 2; }
  for value in $values; do
    from="$points/$series/$key=$value.json" to="$out/$key=$value/summary.json"
    [ -f "$from" ] || continue
    if [ -e "$to" ]; then
      kept=$((kept + 1))
      continue
    fi
    mkdir -p "$(dirname "$to")"
    cp "$from" "$to"
    # The point's run.log, where it was committed beside its summary, gives the table its wall time.
    log="$points/$series/$key=$value.run.log"
    [ -f "$log" ] && [ ! -e "$out/$key=$value/run.log" ] && cp "$log" "$out/$key=$value/run.log"
    echo "restored $series $key=$value -> $to"
    restored=$((restored + 1))
  done
done
echo "restore_study_points: $restored restored, $kept already there"
