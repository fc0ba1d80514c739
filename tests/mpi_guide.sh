#!/usr/bin/env bash
# Monte Carlo of a feedback law on MPI ranks, on loopback: three ranks (two
# workers, more ranks than cores) fly the same trials as a serial run, with a
# disturbance on every flight, and write the same rows and statistics; the
# law comes from a small field fitted here. An error on the ranks ends the job
# with the rank's message.
# Usage: mpi_guide.sh CLI MPIEXEC WORK_DIR
set -euo pipefail
cli=$1
mpiexec=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
ranks() { "$mpiexec" --allow-run-as-root --oversubscribe -np 3 "$@"; }

id=orbit-insertion
"$cli" field "$id" --out "$work/field.jsonl" --quiet >/dev/null
"$cli" fit-law "$work/field.jsonl" --out "$work/law.json" >/dev/null
guide=(guide "$id" --model "$work/law.json" --field "$work/field.jsonl" --trials 8 --seed 3
  --disturb 0.5:0.01,0.01,0.01,0.01 --quiet)
"$cli" "${guide[@]}" --json "$work/serial.json" >"$work/serial.log"
ranks "$cli" "${guide[@]}" --json "$work/mpi.json" >"$work/mpi.log" 2>&1 ||
  { cat "$work/mpi.log"; exit 1; }
grep -q "on 3 ranks" "$work/mpi.log" || { cat "$work/mpi.log"; exit 1; }
# The terminal line is the serial one but for where it ran.
diff <(head -n 1 "$work/serial.log") <(grep "^fieldguide guide" "$work/mpi.log" | sed 's/ on 3 ranks//')
# Every row and the summary, exactly (the model's timing aside).
python3 - "$work/serial.json" "$work/mpi.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert len(a["trials"]) == 8, len(a["trials"])
for i, (r, s) in enumerate(zip(a["trials"], b["trials"])):
    assert r == s, f"trial {i} differs:\n{r}\n{s}"
assert a["trials"] == b["trials"] and a["summary"] == b["summary"], (a["summary"], b["summary"])
print("8 trials and the summary equal the serial run's:", a["summary"]["within_1e-3"], "within 1e-3")
PY
# An error on the ranks (the law of another problem) ends the job and says where.
if ranks "$cli" guide orbit-transfer --model "$work/law.json" --trials 4 >"$work/bad.log" 2>&1; then
  echo "a law of another problem did not end the job"
  exit 1
fi
grep -q "fieldguide guide: rank [0-9] of 3: .*not 'orbit-transfer'" "$work/bad.log" ||
  { cat "$work/bad.log"; exit 1; }
