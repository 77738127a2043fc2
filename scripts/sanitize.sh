#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer into
# build-sanitize/ (CMake option CAR3_SANITIZE) and runs the whole CTest suite
# under them: any report (memory error, leak, undefined behaviour) aborts the
# program, so the test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# -O1 -g: readable stacks at a tolerable speed; NDEBUG as in the Release build,
# so the checked code is the shipped code.
cmake -S . -B build-sanitize -DCAR3_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" -DCAR3_TEST_TIMEOUT_SCALE=10 >/dev/null
# at most 2 jobs: the Mesh_3 unit alone needs several GB under ASan
cmake --build build-sanitize -j2
# Any report aborts (exit 134): with the sanitizers' default exit code 1 a
# report in car_resize would look like its "no valid result" exit.
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
ctest --test-dir build-sanitize --output-on-failure -j2
