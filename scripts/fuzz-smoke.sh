#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each on its seed
# corpus for SECONDS (default 60), after replaying every input that ever
# crashed a target (fuzz/regressions/). Exits non-zero on any crash, and on
# any input that runs past 30 s (a hang must not eat the CI budget: libFuzzer's
# own limit is 20 minutes).
# Usage: scripts/fuzz-smoke.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for target in config model field csv; do
  bin=build/fuzz/fuzz/fuzz_$target
  # Regressions first: each input once (a directory of files, no mutation).
  if [ -d "fuzz/regressions/$target" ]; then
    "$bin" -runs=0 -timeout=30 "fuzz/regressions/$target" >"$work/$target-regressions.log" 2>&1 ||
      { cat "$work/$target-regressions.log"; echo "FAIL: $target regression input crashed"; exit 1; }
  fi
  mkdir -p "$work/$target"
  cp "fuzz/corpus/$target/"* "$work/$target/"
  (cd "$work" && "$OLDPWD/$bin" "$work/$target" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 \
    -print_final_stats=1 >"$work/$target.log" 2>&1) ||
    { tail -40 "$work/$target.log"; echo "FAIL: fuzz_$target crashed; the input is in the log above"; exit 1; }
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$target.log")
  echo "fuzz_$target: ${seconds} s, ${runs:-?} inputs, no crash"
done
