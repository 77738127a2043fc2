#!/usr/bin/env bash
# Fuzzing, outside the CI: builds the libFuzzer harnesses of test/fuzz with
# clang (AddressSanitizer, UndefinedBehaviorSanitizer) into build-fuzz/ and
# runs each for SECONDS (600) on its committed corpus and hand-written seeds.
# The corpus test/fuzz/corpus/NAME is then replaced by the minimised union
# of itself and what the run found; crashes are kept in
# build-fuzz/fuzz/NAME/artifacts/ (ignored by git), logs beside them.
#
#   bash scripts/fuzz.sh [SECONDS] [NAME...]   (NAME: all four by default)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
fuzzers=("$@")
[ ${#fuzzers[@]} -gt 0 ] ||
  fuzzers=(fuzz_region_spec fuzz_cli_options fuzz_model_reader fuzz_pipeline)

bash scripts/install-deps.sh clang libclang-rt-14-dev

CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCAR3_BUILD_FUZZERS=ON -DCAR3_BUILD_TESTS=OFF >/dev/null
# -j2 at most: the Mesh_3 unit alone takes about 4 GB to compile
cmake --build build-fuzz -j2 --target fuzzers

# stack traces for UndefinedBehaviorSanitizer reports too
export UBSAN_OPTIONS=print_stacktrace=1
status=0
for name in "${fuzzers[@]}"; do
  work=build-fuzz/fuzz/$name
  corpus=test/fuzz/corpus/$name
  mkdir -p "$work/corpus" "$work/artifacts" "$corpus"
  # the pipeline meshes and solves; the parsers should take microseconds
  timeout=10
  [ "$name" = fuzz_pipeline ] && timeout=30
  echo "fuzz.sh: $name for $seconds s (log: $work/log)"
  "build-fuzz/test/fuzz/$name" "$work/corpus" "$corpus" "test/fuzz/seeds/$name" \
    -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=3072 \
    -max_len=4096 -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
    >"$work/log" 2>&1 || { status=1; echo "fuzz.sh: $name found a problem, see $work/log"; }
  grep -E '^#[0-9]+ +DONE' "$work/log" || tail -n 5 "$work/log"
  # minimise into a fresh folder, then replace the committed corpus by it
  rm -rf "$work/merged" && mkdir "$work/merged"
  "build-fuzz/test/fuzz/$name" -merge=1 -timeout="$timeout" "$work/merged" "$corpus" "$work/corpus" \
    >"$work/merge.log" 2>&1
  rm -rf "$corpus" && mv "$work/merged" "$corpus"
  echo "fuzz.sh: $name corpus: $(ls "$corpus" | wc -l) files"
done
exit "$status"
