#!/usr/bin/env bash
# Installs every Debian package the project builds, tests and benchmarks with,
# and the packages given as arguments (scripts/fuzz.sh: clang). Idempotent:
# packages already present are left alone; safe to run repeatedly.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libcgal-dev libeigen3-dev libtbb-dev libboost-dev
  libgmp-dev libmpfr-dev libsuitesparse-dev
  # OpenBLAS for CHOLMOD instead of the reference BLAS: factor 2.9x and
  # back-substitution 2.3x faster; the threaded build, whose locks let the
  # solvers factorise the three axes at once (at one thread of its own,
  # which car_resize sets; bench/RESULTS.md, "BLAS under CHOLMOD")
  libopenblas0-pthread
  libpng-dev
  libgtest-dev googletest
  # the `doc` target and its test (every public declaration documented)
  doxygen
)
# CGAL's sample models (data.tar.gz) for tests on real data; without its
# recommended Qt5 stack, which the data does not need.
data_packages=(libcgal-demo)

missing=()
for p in "${packages[@]}" "${data_packages[@]}" "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: missing packages: ${missing[*]} (run as root to install)" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
