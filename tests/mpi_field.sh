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
# shellcheck source=mpi_support.sh
source "$(dirname "$0")/mpi_support.sh"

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
kill_a_rank "$work/kill.jsonl" 6 "^$cli field $id --extremals $n --out $work/kill.jsonl" \
  "$work/kill.log" "$cli" field "$id" --extremals $n --out "$work/kill.jsonl" --quiet
kept=$(($(wc -l <"$work/kill.jsonl") - 1))
ranks "$cli" field "$id" --extremals $n --out "$work/kill.jsonl" --quiet >"$work/resume.log" 2>&1 ||
  { cat "$work/resume.log"; exit 1; }
grep -q "([1-9][0-9]* read back from the file)" "$work/resume.log" || { cat "$work/resume.log"; exit 1; }
cmp "$work/kill-serial.jsonl" "$work/kill.jsonl"
echo "killed after $kept extremals; resumed; identical to the serial field"
