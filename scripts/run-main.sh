#!/usr/bin/env bash
# Installs the dependencies, builds the release preset and runs the main job:
# the reproduction report of the seed's experiments (quick set, about a
# minute): out/report/index.html (tables and figures) and out/report/report.json.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release
./build/release/fieldguide reproduce --out out/report
echo "open out/report/index.html (figures as PNG and SVG beside it); numbers in out/report/report.json"
