#!/usr/bin/env bash
# Builds the release preset and runs every benchmark with its peer in the same
# run; results go to out/bench/ and are summarized in docs/benchmarks.md.
# Peers come from Debian: libpagmo-dev (PSO), python3-sklearn, python3-openturns.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
peers=(libpagmo-dev python3-sklearn python3-openturns python3-numpy)
missing=()
for p in "${peers[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
cmake --preset release
cmake --build --preset release
mkdir -p out/bench
./build/release/bench/bench_numerics --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
./build/release/bench/bench_pso_peer --runs 10 --json out/bench/pso_peer.json
./build/release/bench/bench_collocation
./build/release/bench/bench_remote_tasks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
./build/release/bench/bench_kriging --json out/bench/kriging.json
/usr/bin/python3 bench/kriging_peers.py --json out/bench/kriging_peers.json
/usr/bin/python3 bench/python_overhead.py --bench build/release/bench/bench_kriging \
  --json out/bench/python_overhead.json
/usr/bin/python3 bench/swarm_reproduction.py --runs 10 --config seed,tuned --pipeline --out out/bench/swarm
