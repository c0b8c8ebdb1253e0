#!/usr/bin/env bash
# The README's test command: install what is missing, build (Release), run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
scripts/build.sh
cd build && ctest --output-on-failure -j"$(nproc)" --timeout 600
