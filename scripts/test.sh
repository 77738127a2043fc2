#!/usr/bin/env bash
# Builds (installing dependencies if missing) and runs the whole test suite:
# GoogleTest cases, the command-line contract and the examples, through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
