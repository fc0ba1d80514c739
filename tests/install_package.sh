#!/usr/bin/env bash
# The tutorial as a new user runs it: install fieldguide into a fresh prefix,
# build examples/brachistochrone from its own folder with find_package, run it
# (it checks itself against the exact cycloid and exits non-zero on a miss),
# then its command-line tool (every fieldguide command for the user's problem),
# and examples/pursuit, the games chapter; with PYTHON given, the Python
# example (docs/python.md) on the installed module with the tutorial's
# problem loaded as a plugin.
# With MODE deb, the prefix is the Debian package's instead: built by cpack
# from the same build, checked (its dependencies resolve from Debian's
# archive, its files are where Debian's tools look) and unpacked.
# Usage: install_package.sh BUILD_DIR SOURCE_DIR WORK_DIR [PYTHON] [install|deb]
set -euo pipefail
build=$1
src=$2
work=$3
python=${4:-}
mode=${5:-install}
rm -rf "$work"
mkdir -p "$work"
if [ "$mode" = deb ]; then
  (cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" >"$work/cpack.log" 2>&1) ||
    { cat "$work/cpack.log"; exit 1; }
  deb=$(ls "$work"/fieldguide_*.deb)
  # Into a file first: grep -q closing the pipe early would fail the pipeline.
  dpkg-deb --info "$deb" >"$work/info.txt"
  grep -q "Depends: .*coinor-libipopt-dev" "$work/info.txt" ||
    { cat "$work/info.txt"; echo "the package does not depend on IPOPT"; exit 1; }
  dpkg-deb --contents "$deb" >"$work/contents.txt"
  for f in ./usr/bin/fieldguide ./usr/include/fieldguide/version.hpp \
    ./usr/include/fieldguide/problems/seed_problems.hpp \
    ./usr/lib/python3/dist-packages/fieldguide/__init__.py \
    ./usr/share/fieldguide/experiments/3.2.toml; do
    grep -q " $f\$" "$work/contents.txt" || { echo "the package lacks $f"; exit 1; }
  done
  grep -q "/cmake/fieldguide/fieldguideConfig.cmake$" "$work/contents.txt"
  grep -q "/libfieldguide_problems.a$" "$work/contents.txt" ||
    { echo "the package lacks the problems' library"; exit 1; }
  # What `apt install ./fieldguide_*.deb` would do, without doing it.
  apt-get install --simulate --no-install-recommends "$deb" >"$work/apt.log" 2>&1 ||
    { cat "$work/apt.log"; exit 1; }
  dpkg-deb -x "$deb" "$work/unpacked"
  prefix=$work/unpacked/usr
else
  cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
  prefix=$work/prefix
fi
test -f "$prefix/lib/cmake/fieldguide/fieldguideConfig.cmake" ||
  test -f "$prefix/lib/x86_64-linux-gnu/cmake/fieldguide/fieldguideConfig.cmake"
# The experiments' run configs, installed as the repository has them.
cmp "$src/experiments/5.4.toml" "$prefix/share/fieldguide/experiments/5.4.toml"
cp -r "$src/examples/brachistochrone" "$work/app"
cmake -S "$work/app" -B "$work/app/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log"
cmake --build "$work/app/build" -j 2 >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
(cd "$work" && "$work/app/build/brachistochrone")
# The same problem through the fieldguide commands, in the user's own tool
# (cli.cpp registers it): listed, and solved by collocation (exit 0: the NLP
# converged), its control re-flown in agreement (the JSON's "verified").
"$work/app/build/brachistochrone_cli" list >"$work/cli_list.txt"
grep -q '^brachistochrone ' "$work/cli_list.txt"
"$work/app/build/brachistochrone_cli" solve brachistochrone --method gpm \
  --json "$work/cli_solve.json" >"$work/cli_solve.log"
grep -q '"verified": true' "$work/cli_solve.json" ||
  { cat "$work/cli_solve.log"; echo "the user's tool returned an unverified solution"; exit 1; }
# The games chapter: a pursuit-evasion game to its saddle point, both best
# responses and a feedback law, checked against the exact capture time.
cp -r "$src/examples/pursuit" "$work/pursuit"
cmake -S "$work/pursuit" -B "$work/pursuit/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure-pursuit.log"
cmake --build "$work/pursuit/build" -j 2 >"$work/build-pursuit.log" 2>&1 ||
  { cat "$work/build-pursuit.log"; exit 1; }
(cd "$work" && "$work/pursuit/build/pursuit")
# The law it exported compiles as strict C99 on its own.
cc -std=c99 -pedantic-errors -Wall -Wextra -Werror -O2 -c "$work/brachistochrone_law.c" \
  -o "$work/brachistochrone_law.o"
# Python: the installed module, the tutorial's problem as a plugin built from
# the user's folder, the whole pipeline checked against the exact cycloid.
if [ -n "$python" ]; then
  pydir=$(ls -d "$prefix"/lib/python3*/dist-packages)
  test -f "$pydir/fieldguide/__init__.py"
  PYTHONPATH="$pydir" "$python" "$src/python/examples/brachistochrone.py" \
    --plugin "$work/app/build/libbrachistochrone_problems.so" --out "$work/python" \
    >"$work/python.log" 2>&1 || { cat "$work/python.log"; exit 1; }
  test -s "$work/python/brachistochrone_trajectory.png"
  test -s "$work/python/brachistochrone_flights.png"
fi
