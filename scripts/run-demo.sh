#!/usr/bin/env bash
# From a fresh Debian 12 machine: install dependencies, build (Release), run the main demo on a shipped scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
scenario=${1:-scenarios/maze.yaml}
if [ -x build/bin/frtree_navigate ]; then
    build/bin/frtree_navigate --scenario "$scenario" --json build/demo.json --png build/demo.png
else
    build/bin/frtree_scenario_info --scenario "$scenario"
fi
