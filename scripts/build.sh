#!/usr/bin/env bash
# Configures and builds hopperflow (Release) in build/; prints the binary's path.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
