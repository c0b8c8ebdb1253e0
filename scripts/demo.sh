#!/usr/bin/env bash
# The README's demo command: install what is missing, build (Release), then the study's reference
# hopper end to end from its settled packing (configs/demo.ini): discharge with the analysis grid
# sampled in situ (run.h5 + run.xdmf), analyse with the default settings (probe z = 40), print the
# findings, draw the figures. Each call writes a new folder runs/demo-<time>; nothing earlier is
# overwritten.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
scripts/build.sh hopperflow   # the demo needs the executable only, not the tests
out="runs/demo-$(date +%Y%m%d-%H%M%S)"
build/hopperflow validate --format table
build/hopperflow run configs/demo.ini --out "$out"
build/hopperflow analyze "$out/run.h5" --out "$out/analysis.h5" --summary "$out/summary.json" | tee "$out/findings.txt"
/usr/bin/python3 analysis/plots/make_figures.py "$out/analysis.h5" --out "$out/figures"
echo
echo "demo done: $out (run.h5, run.xdmf for ParaView, analysis.h5, summary.json, figures/)"
