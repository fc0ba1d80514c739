#!/usr/bin/env bash
# Installs the dependencies, builds the release preset and runs the main job:
# the seed's published optimal solutions flown through fieldguide's dynamics,
# compared with the seed's figures (output in out/replay).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release
mkdir -p out/replay
./build/release/fieldguide replay --json out/replay/replay.json --csv-dir out/replay
echo "results: out/replay/replay.json and one trajectory CSV per problem in out/replay/"
