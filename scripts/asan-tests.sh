#!/usr/bin/env bash
# The sanitizer CI step: installs the dependencies, builds the library and the
# tests with AddressSanitizer + UndefinedBehaviorSanitizer (preset asan:
# -O2 -g1, half the build time of -O3 -g; every UBSan check fatal) and runs the default suite
# under them (labels slow and package excluded, and the eight longest
# reproductions, named in the asan test preset of CMakePresets.json: the
# release stage runs them). Exits non-zero on any failure or sanitizer report. The last stage of scripts/run-tests.sh; run it
# alone to check just this (docs/reliability.md gives the times).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --with-browser
cmake --preset asan
cmake --build --preset asan
echo "sanitizer build: $SECONDS s"
ASAN_OPTIONS=detect_leaks=1 \
  ctest --preset asan
echo "sanitizer build and tests: $SECONDS s"
