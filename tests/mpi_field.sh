#!/usr/bin/env bash
# A field of extremals on MPI ranks, on loopback: three ranks (two workers,
# more ranks than cores) write the same file as a serial run, byte for byte,
# for a collocation field and a shooting field; a rank killed mid-run ends
# the job, and rerunning the same command resumes it to that same file.
# Usage: mpi_field.sh CLI MPIEXEC WORK_DIR
set -euo pipefail
cli=$1
mpiexec=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
ranks() { "$mpiexec" --allow-run-as-root --oversubscribe -np 3 "$@"; }

for id in orbit-insertion orbit-transfer; do
  "$cli" field "$id" --out "$work/$id-serial.jsonl" --quiet >/dev/null
  ranks "$cli" field "$id" --out "$work/$id-mpi.jsonl" --quiet >"$work/$id-mpi.log" 2>&1 ||
    { cat "$work/$id-mpi.log"; exit 1; }
  grep -q "on 3 ranks" "$work/$id-mpi.log" || { cat "$work/$id-mpi.log"; exit 1; }
  cmp "$work/$id-serial.jsonl" "$work/$id-mpi.jsonl"
done

# Kill one rank once the file holds a few extremals (progress, not time, sets the point).
id=orbit-transfer
n=60
"$cli" field "$id" --extremals $n --out "$work/kill-serial.jsonl" --quiet >/dev/null
ranks "$cli" field "$id" --extremals $n --out "$work/kill.jsonl" --quiet >"$work/kill.log" 2>&1 &
job=$!
for _ in $(seq 1 1200); do
  if [ -f "$work/kill.jsonl" ] && [ "$(wc -l <"$work/kill.jsonl")" -ge 6 ]; then break; fi
  sleep 0.05
done
# A rank, not the launcher: its command line starts with the program itself.
rank_pattern="^$cli field $id --extremals $n --out $work/kill.jsonl"
victim=$(pgrep -f "$rank_pattern" | sort -n | tail -n 1)
test -n "$victim" || { echo "no rank to kill"; cat "$work/kill.log"; exit 1; }
kill -9 "$victim"
if wait "$job"; then
  echo "the job went on as if nothing happened after a rank was killed"
  exit 1
fi
# The launcher says which rank died, and no rank is left behind.
grep -qi "signal 9" "$work/kill.log" || { cat "$work/kill.log"; exit 1; }
sleep 1
if pgrep -f "$rank_pattern" >/dev/null; then echo "ranks left running"; exit 1; fi
kept=$(($(wc -l <"$work/kill.jsonl") - 1))
ranks "$cli" field "$id" --extremals $n --out "$work/kill.jsonl" --quiet >"$work/resume.log" 2>&1 ||
  { cat "$work/resume.log"; exit 1; }
grep -q "([1-9][0-9]* resumed" "$work/resume.log" || { cat "$work/resume.log"; exit 1; }
cmp "$work/kill-serial.jsonl" "$work/kill.jsonl"
echo "killed after $kept extremals; resumed; identical to the serial field"
