#!/usr/bin/env bash
# Build hotbed with AddressSanitizer and UndefinedBehaviorSanitizer in its own build directory and
# run tests under them (docs/robustness.md). Any sanitizer report fails the run: ASan aborts on the
# first error, UBSan is built with -fno-sanitize-recover so it aborts too.
#
# Usage: scripts/sanitize.sh [--smoke] [build-dir]   (default build dir: build-asan next to the sources)
#   (no option)  build everything, run the whole non-long suite (about 10 times the normal suite's
#                time: by hand, not in CI)
#   --smoke      what CI runs (scripts/test.sh): build only the hotbed executable, the unit tests of
#                the input readers and the three fuzz harnesses, then run every test that drives
#                hotbed from its command line on small inputs (labels cli, bad_input, checkpoint,
#                without verification, bench, tutorial, interop, paper, long: the bad-input corpus,
#                the checkpoint and signal tests, scene check, study refusals), the reader unit
#                tests, and each fuzz harness for HOTBED_FUZZ_SECONDS (default 60, as issue 10 asks) from its seeds.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
smoke=0
if [ "${1:-}" = "--smoke" ]; then smoke=1; shift; fi
build="${1:-$here/build-asan}"
# clang with -O1 and no -g: with -O2 -g, ASan + UBSan on the Eigen-heavy solvers compile for tens
# of minutes. fuzzer-no-link adds libFuzzer's coverage hooks (the ASan runtime provides them for the
# test executables), so the fuzz harnesses (fuzz/) are built and linked here too.
flags="-O1 -fsanitize=address,undefined -fsanitize=fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_COMPILER=clang++ \
  "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
if [ "$smoke" = 0 ]; then
  cmake --build "$build" -j"$(nproc)"
  cd "$build"
  exec ctest --output-on-failure -j"$(nproc)" -LE long --timeout 1800
fi

readers=(test_core test_bad_input test_checkpoint test_dem_arrangement test_coupling_scene_keys)
start=$(date +%s)
cmake --build "$build" -j"$(nproc)" --target hotbed "${readers[@]}" fuzz_scene fuzz_csv fuzz_checkpoint
echo "sanitize --smoke: instrumented build took $(( $(date +%s) - start )) s"
cd "$build"
start=$(date +%s)
status=0
ctest --output-on-failure -j"$(nproc)" --timeout 600 \
  -L '^(cli|bad_input|checkpoint)$' -LE '^(verification|bench|tutorial|interop|paper|long)$' || status=1
regex="^($(IFS='|'; echo "${readers[*]}"))\$"
ctest --output-on-failure -j"$(nproc)" --timeout 600 -R "$regex" || status=1
echo "sanitize --smoke: tests under the sanitizers took $(( $(date +%s) - start )) s"
HOTBED_FUZZ_BUILD="$build" HOTBED_FUZZ_NO_BUILD=1 \
  bash "$here/scripts/fuzz.sh" "${HOTBED_FUZZ_SECONDS:-60}" || status=1
exit "$status"
