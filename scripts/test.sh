#!/usr/bin/env bash
# Build hotbed from scratch and run every test except the paper-scale ones (label `long`), then
# the sanitizer smoke: an AddressSanitizer + UndefinedBehaviorSanitizer build of the hotbed
# executable and its input readers, the command-line, bad-input corpus and checkpoint tests under
# it, and a short run of each fuzz harness (scripts/sanitize.sh --smoke, docs/robustness.md).
# This is exactly what CI runs (.ci/run).
# Usage: scripts/test.sh [build-dir]   (the instrumented build goes to BUILD-asan)
#   HOTBED_SANITIZE=0 skips the sanitizer smoke (a quicker local run; CI never sets it).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)"
cd "$build"
# ctest -j runs tests side by side on every core already: each hotbed run keeps to one DEM thread
# (a command's default is every core, and OpenMP threads that wait by spinning on an oversubscribed
# machine cost many times their work; docs/performance.md). Tests that check threads set them.
export HOTBED_THREADS="${HOTBED_THREADS:-1}"
ctest --output-on-failure -j"$(nproc)" -LE long --timeout 900
if [ "${HOTBED_SANITIZE:-1}" != 0 ]; then
  bash "$here/scripts/sanitize.sh" --smoke "$build-asan"
fi
