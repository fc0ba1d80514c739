#!/usr/bin/env bash
# Installs fieldguide's build and test dependencies from Debian 12's packages.
# Safe to run again: apt skips what is already installed.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
packages=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev coinor-libipopt-dev libboost-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  python3-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
  libopenmpi-dev openmpi-bin procps pmccabe
)
# procps: pgrep, for the MPI kill-and-resume test; pmccabe: the function-length test.
# --with-browser: Chromium, for the test that renders the report as a user sees it.
# --with-fuzz: clang and its libFuzzer runtime, for scripts/fuzz-smoke.sh.
for option in "$@"; do
  case "$option" in
    --with-browser) packages+=(chromium) ;;
    --with-fuzz) packages+=(clang-14 libclang-rt-14-dev) ;;
    *) echo "install-deps.sh: unknown option $option" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
