#!/usr/bin/env bash
# Installs the dependencies, builds the release preset and runs the default
# test suite (everything not labelled 'slow'), then the Python module's pytest
# suite (docs/python.md), then a one-minute fuzz smoke run
# per loader (scripts/fuzz-smoke.sh), then the suite under AddressSanitizer +
# UndefinedBehaviorSanitizer (scripts/asan-tests.sh, the longest stage; the
# asan test preset leaves out the six longest reproductions, which the release
# stage runs). Each stage prints its wall time, so a CI log shows where the
# budget goes (docs/reliability.md keeps the measured times).
# Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."

# Runs one stage and prints its wall time, also when it fails.
stage() {
  local name=$1 start=$SECONDS rc=0
  shift
  "$@" || rc=$?
  echo "stage '$name': $((SECONDS - start)) s (exit $rc)"
  return $rc
}

stage install bash scripts/install-deps.sh --with-browser --with-fuzz
stage configure cmake --preset release
stage build cmake --build --preset release
stage tests ctest --preset release
stage python ctest --preset python
stage fuzz-smoke bash scripts/fuzz-smoke.sh 60
stage sanitizers bash scripts/asan-tests.sh
echo "all stages passed in $SECONDS s"
