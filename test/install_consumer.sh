#!/usr/bin/env bash
# Installs the built tree into a fresh prefix, then configures, builds and
# runs an outside project (test/consumer) that finds the package there with
# find_package(Content_aware_resizing_3) and links its one target.
#   install_consumer.sh BUILD_DIR WORK_DIR MODEL
set -euo pipefail
build=${1:?usage: install_consumer.sh BUILD_DIR WORK_DIR MODEL}
work=${2:?}
model=${3:?}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
for installed in include/CGAL/Content_aware_resizing_3/resize.h \
                 include/CGAL/Content_aware_resizing_3/version.h \
                 lib/cmake/Content_aware_resizing_3/Content_aware_resizing_3Config.cmake \
                 bin/car_resize share/doc/Content_aware_resizing_3/LICENSE; do
  test -e "$work/prefix/$installed" || { echo "not installed: $installed"; exit 1; }
done
# only the install prefix: not the build tree, not the sources
cmake -S "$here/consumer" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log"
cmake --build "$work/build" >"$work/build.log"
"$work/build/consumer" "$model"
"$work/prefix/bin/car_resize" --version
