# Shared by the MPI tests (sourced): a launcher on loopback, and a rank
# killed once a file the job appends to holds enough lines.

# ranks CMD...: CMD on three ranks (two workers, more ranks than cores).
ranks() { "$mpiexec" --allow-run-as-root --oversubscribe -np 3 "$@"; }

# kill_a_rank FILE LINES PATTERN LOG CMD...: starts CMD on the ranks (output
# in LOG), waits until FILE holds LINES lines (progress, not time, sets the
# point), kills the rank whose command line matches PATTERN (a rank, not
# the launcher: its command line starts with the program itself), and
# checks that the job ended, that the launcher named the signal and that no
# rank is left running.
kill_a_rank() {
  local file=$1 lines=$2 pattern=$3 log=$4
  shift 4
  ranks "$@" >"$log" 2>&1 &
  local job=$!
  for _ in $(seq 1 1200); do
    if [ -f "$file" ] && [ "$(wc -l <"$file")" -ge "$lines" ]; then break; fi
    sleep 0.05
  done
  local victim
  victim=$(pgrep -f "$pattern" | sort -n | tail -n 1)
  test -n "$victim" || { echo "no rank to kill"; cat "$log"; exit 1; }
  kill -9 "$victim"
  if wait "$job"; then
    echo "the job went on as if nothing happened after a rank was killed"
    exit 1
  fi
  grep -qi "signal 9" "$log" || { cat "$log"; exit 1; }
  sleep 1
  if pgrep -f "$pattern" >/dev/null; then echo "ranks left running"; exit 1; fi
}
