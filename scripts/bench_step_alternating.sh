#!/usr/bin/env bash
# Two hopperflow builds timed alternately with `bench step` (A, B, A, B, ...), so that a shared,
# noisy machine slows both alike; prints every run and, per thread count, both medians and the
# median of the per-alternation ratios B/A.
# usage: scripts/bench_step_alternating.sh BIN_A BIN_B [ALTERNATIONS=3] [bench step options,
#        default --steps 2000 --repeats 3]
set -euo pipefail
[ $# -ge 2 ] || { sed -n 2,6p "$0" >&2; exit 2; }
a=$1 b=$2 n=${3:-3}
shift $(( $# >= 3 ? 3 : 2 ))
opts=("$@")
[ ${#opts[@]} -gt 0 ] || opts=(--steps 2000 --repeats 3)
for bin in "$a" "$b"; do [ -x "$bin" ] || { echo "not an executable: $bin" >&2; exit 2; }; done
out=$(mktemp /tmp/bench_step_alternating.XXXXXX)
for k in $(seq "$n"); do
  for tag in A B; do
    bin=$a; [ $tag = B ] && bin=$b
    "$bin" bench step --threads 1,2 --format csv "${opts[@]}" | grep -v '^threads' | sed "s/^/$tag,$k,/" | tee -a "$out"
  done
done
python3 - "$out" <<'PY'
import csv, statistics as st, sys
rows = list(csv.reader(open(sys.argv[1])))
for t in sorted({r[2] for r in rows}, key=int):
    a = [float(r[6]) for r in rows if r[0] == 'A' and r[2] == t]
    b = [float(r[6]) for r in rows if r[0] == 'B' and r[2] == t]
    print(f"{t} threads: A median {st.median(a)/1e6:.2f} M, B median {st.median(b)/1e6:.2f} M, "
          f"median of ratios B/A {st.median([y / x for x, y in zip(a, b)]):.2f}")
PY
