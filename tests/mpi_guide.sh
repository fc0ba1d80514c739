#!/usr/bin/env bash
# Monte Carlo of a feedback law on MPI ranks, on loopback: three ranks (two
# workers, more ranks than cores) fly the same trials as a serial run, with a
# disturbance on every flight, and write the same rows and statistics; the
# law comes from a small field fitted here. A rank killed mid-run ends the
# job, and rerunning the command with its journal flies only the rest, to
# the serial rows. An error on the ranks ends the job with the rank's message.
# Usage: mpi_guide.sh CLI MPIEXEC WORK_DIR
set -euo pipefail
cli=$1
mpiexec=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
# shellcheck source=mpi_support.sh
source "$(dirname "$0")/mpi_support.sh"

id=orbit-insertion
"$cli" field "$id" --out "$work/field.jsonl" --quiet >/dev/null
"$cli" fit-law "$work/field.jsonl" --out "$work/law.json" >/dev/null
guide=(guide "$id" --model "$work/law.json" --field "$work/field.jsonl" --trials 8 --seed 3
  --disturb 0.5:0.01,0.01,0.01,0.01 --quiet)
"$cli" "${guide[@]}" --json "$work/serial.json" >"$work/serial.log"
ranks "$cli" "${guide[@]}" --json "$work/mpi.json" >"$work/mpi.log" 2>&1 ||
  { cat "$work/mpi.log"; exit 1; }
grep -q "on 3 ranks" "$work/mpi.log" || { cat "$work/mpi.log"; exit 1; }
same_rows() {
  python3 - "$@" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
n = int(sys.argv[3])
assert len(a["trials"]) == n, len(a["trials"])
for i, (r, s) in enumerate(zip(a["trials"], b["trials"])):
    assert r == s, f"trial {i} differs:\n{r}\n{s}"
assert a["trials"] == b["trials"] and a["summary"] == b["summary"], (a["summary"], b["summary"])
print(n, "trials and the summary equal the serial run's:", a["summary"]["within_1e-3"], "within 1e-3")
PY
}

# The terminal line is the serial one but for where it ran.
diff <(head -n 1 "$work/serial.log") <(grep "^fieldguide guide" "$work/mpi.log" | sed 's/ on 3 ranks//')
# Every row and the summary, exactly (the model's timing aside).
same_rows "$work/serial.json" "$work/mpi.json" 8

# Kill a rank once the journal holds a few trials.
n=40
long=(guide "$id" --model "$work/law.json" --field "$work/field.jsonl" --trials $n --seed 4 --quiet)
"$cli" "${long[@]}" --json "$work/serial40.json" --csv "$work/serial40.csv" >/dev/null
kill_a_rank "$work/journal.jsonl" 6 "^$cli guide $id .*--journal $work/journal.jsonl" \
  "$work/kill.log" "$cli" "${long[@]}" --journal "$work/journal.jsonl"
kept=$(($(wc -l <"$work/journal.jsonl") - 1))
test "$kept" -lt $n || { echo "the kill came too late: $kept of $n trials were done"; exit 1; }
ranks "$cli" "${long[@]}" --journal "$work/journal.jsonl" --json "$work/resumed.json" \
  --csv "$work/resumed.csv" >"$work/resume.log" 2>&1 || { cat "$work/resume.log"; exit 1; }
grep -q "; $kept taken from the journal" "$work/resume.log" || { cat "$work/resume.log"; exit 1; }
same_rows "$work/serial40.json" "$work/resumed.json" $n
# The first flight's trajectory, which a journal does not keep, is flown again.
cmp "$work/serial40.csv" "$work/resumed.csv"
echo "killed after $kept trials; resumed"

# An error on the ranks (the law of another problem) ends the job and says where.
if ranks "$cli" guide orbit-transfer --model "$work/law.json" --trials 4 >"$work/bad.log" 2>&1; then
  echo "a law of another problem did not end the job"
  exit 1
fi
grep -q "fieldguide guide: rank [0-9] of 3: .*not 'orbit-transfer'" "$work/bad.log" ||
  { cat "$work/bad.log"; exit 1; }
