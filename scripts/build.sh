#!/usr/bin/env bash
# Configures and builds hopperflow (Release) in build/; targets may be named (default: all).
# usage: scripts/build.sh [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
if (($#)); then
  cmake --build build -j"$(nproc)" --target "$@"
else
  cmake --build build -j"$(nproc)"
fi
