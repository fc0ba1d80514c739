#!/usr/bin/env bash
# Lists every function of the library, the problems and the Python bindings
# longer than LIMIT lines (default 80), as pmccabe measures them, and exits 1
# if there is one (77, a skipped test, when pmccabe is not installed).
#   scripts/function-lengths.sh SOURCE_ROOT [LIMIT]
# Files pmccabe cannot parse are named as not measured.
set -euo pipefail
root=${1:?usage: function-lengths.sh SOURCE_ROOT [LIMIT]}
limit=${2:-80}
if ! command -v pmccabe > /dev/null; then
  echo "pmccabe is not installed (scripts/install-deps.sh installs it)"
  exit 77
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$root"
shopt -s nullglob
files=(src/*/*.cpp src/*/*/*.cpp include/fieldguide/*/*.hpp problems/*.cpp problems/classic/*.cpp python/src/*.cpp)
# pmccabe predates C++14's digit separators (200'000 reads as a character
# literal): measure copies without them, so line numbers stay the same.
for f in "${files[@]}"; do
  mkdir -p "$scratch/$(dirname "$f")"
  sed -E "s/([0-9])'([0-9])/\1\2/g" "$f" > "$scratch/$f"
done
cd "$scratch"
pmccabe "${files[@]}" 2> errors.txt | awk -F'\t' -v L="$limit" '$5 > L {print $5 " lines: " $6}' \
  | sort -rn > long.txt
unparsed=$(sed -nE 's/^"([^"]+)".*/\1/p' errors.txt | sort -u)
echo "${#files[@]} files measured, limit $limit lines per function"
if [ -n "$unparsed" ]; then echo "not measured (pmccabe cannot parse them):" $unparsed; fi
if [ -s long.txt ]; then
  echo "longer than $limit lines:"
  cat long.txt
  exit 1
fi
echo "no function is longer than $limit lines"
