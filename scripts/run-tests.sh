#!/usr/bin/env bash
# Installs the dependencies, builds the release preset and runs the default
# test suite (everything not labelled 'slow'), then a one-minute fuzz smoke run
# per loader (scripts/fuzz-smoke.sh), then the same suite under
# AddressSanitizer + UndefinedBehaviorSanitizer (scripts/asan-tests.sh, the
# longest stage: about 20 min to build and 11 min to run on 2 cores).
# Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --with-browser --with-fuzz
cmake --preset release
cmake --build --preset release
ctest --preset release
bash scripts/fuzz-smoke.sh 60
bash scripts/asan-tests.sh
