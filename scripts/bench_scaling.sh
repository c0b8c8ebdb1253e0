#!/usr/bin/env bash
# Cost growth with N (issue 13): `bench step --grains N` on 50,000, 200,000 and 1,000,000 grains of one
# generated packing kind (bench/packing_generator's dense box, COV 0.4), the three N alternated
# REPEATS times, each N in a process of its own so that its peak RSS is that N's; the memory
# bandwidth bound from `bench stream` first. Every N runs the same steps (the same simulated time).
# Generated packings are kept in CACHE (default /tmp/hf_scale_packings; a million grains take
# ~13 minutes to generate here, once); INNER repeats per process (default 1), median over all.
# Prints every run, then per thread count: median ns per grain-step, its ratio to 50k, peak RSS / N,
# bytes per grain-step, the GB/s they make and that as a fraction of the triad's best.
# usage: scripts/bench_scaling.sh [REPEATS=3] [STEPS=200] [WARMUP=50]
#        (env NS="50000 200000 1000000", CACHE=dir, INNER=1)
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3} steps=${2:-200} warmup=${3:-50}
ns=${NS:-50000 200000 1000000}
cache=${CACHE:-/tmp/hf_scale_packings} inner=${INNER:-1}
[ -x build/hopperflow ] || scripts/build.sh hopperflow
out=$(mktemp -d /tmp/bench_scaling.XXXXXX)
echo "# $(date -u +%FT%TZ) commit $(git rev-parse --short HEAD)$(git diff --quiet || echo -dirty); uptime:$(uptime)"
build/hopperflow bench stream --threads 1,2 --format csv | tee "$out/stream.csv"
for k in $(seq "$repeats"); do
  for n in $ns; do
    build/hopperflow bench step --grains "$n" --steps "$steps" --warmup "$warmup" --repeats "$inner" \
      --threads 1,2 --packing-cache "$cache" --format csv | grep -v '^threads' | sed "s/^/$k,/" | tee -a "$out/step.csv"
  done
done
python3 - "$out" <<'PY'
import csv, statistics as st, sys
d = sys.argv[1]
stream = {r['threads']: float(r['best_gb_s']) for r in csv.DictReader(open(f'{d}/stream.csv'))}
cols = ['rep', 'threads', 'grains', 'steps', 'repeats', 'grain_steps_per_s', 'ns_per_grain_step', 'ms_per_step',
        'broadphase_share', 'rebuilds', 'pairs', 'touching', 'wall_touching', 'crossing_pairs', 'wall_candidates',
        'bytes_per_grain_step', 'achieved_gb_s', 'peak_rss_bytes', 'peak_rss_bytes_per_grain',
        'resident_bytes_per_grain']
rows = [dict(zip(cols, r)) for r in csv.reader(open(f'{d}/step.csv'))]
print('\n| threads | N | runs | median ns/grain-step | ratio to 50k | peak RSS/N (B) | resident/N (B) | pairs/N | '
      'contacts/N | bytes/grain-step | GB/s | fraction of triad best |')
print('|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|')
for t in sorted({r['threads'] for r in rows}, key=int):
    ns_of = lambda n: st.median(float(r['ns_per_grain_step']) for r in rows if r['threads'] == t and r['grains'] == n)
    grains = sorted({r['grains'] for r in rows}, key=int)
    base = ns_of('50000' if '50000' in grains else grains[0])  # the issue's ratios are to 50k
    for n in grains:
        sel = [r for r in rows if r['threads'] == t and r['grains'] == n]
        med = lambda key: st.median(float(r[key]) for r in sel)
        ns_gs = med('ns_per_grain_step')
        b = med('bytes_per_grain_step')
        gbs = b / ns_gs  # bytes per ns = GB/s
        print(f"| {t} | {n} | {len(sel)} | {ns_gs:.1f} | {ns_gs / base:.2f} | {med('peak_rss_bytes_per_grain'):.0f} | "
              f"{med('resident_bytes_per_grain'):.0f} | {med('pairs') / int(n):.2f} | {med('touching') / int(n):.2f} | "
              f"{b:.0f} | {gbs:.2f} | {gbs / stream[t]:.2f} |")
print(f"\ntriad best GB/s: " + ", ".join(f"{t} thread(s) {v:.2f}" for t, v in sorted(stream.items())))
print(f"raw csv: {d}")
PY
