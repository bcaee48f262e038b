#!/usr/bin/env bash
# Build the libFuzzer harnesses (fuzz/) with clang, AddressSanitizer and UndefinedBehaviorSanitizer
# in their own build directory and run each for SECONDS (docs/robustness.md). Seeds: the scenes
# and scene tests (scene), the CSV files under tests/ (csv), the checkpoints of fuzz/corpus/checkpoint/
# (checkpoint). New inputs go to
# BUILD/fuzz-corpus/HARNESS, crashing inputs to BUILD/fuzz-artifacts/HARNESS/. Exits non-zero if a
# harness found a crash, a leak, a sanitizer report or a timeout.
# Usage: scripts/fuzz.sh [SECONDS] [HARNESS...]   (default 60 s, every harness: scene csv checkpoint)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
secs="${1:-60}"
shift || true
harnesses=("$@")
[ "${#harnesses[@]}" -gt 0 ] || harnesses=(scene csv checkpoint)
build="${HOTBED_FUZZ_BUILD:-$here/build-fuzz}"
# HOTBED_FUZZ_NO_BUILD=1: the harnesses are already built in HOTBED_FUZZ_BUILD (scripts/sanitize.sh
# --smoke builds them beside the instrumented tests and calls this script so).
if [ "${HOTBED_FUZZ_NO_BUILD:-0}" != 1 ]; then
  flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    "-DCMAKE_CXX_FLAGS=$flags" >/dev/null
  targets=()
  for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
  cmake --build "$build" --target "${targets[@]}" -j"$(nproc)"
fi

seeds="$build/fuzz-seeds"
rm -rf "$seeds" && mkdir -p "$seeds/scene" "$seeds/csv" "$seeds/checkpoint"
find "$here/scenes" "$here/tests" -name '*.toml' -exec cp -t "$seeds/scene" {} + 2>/dev/null || true
# Seeds with --set overrides (the harness splits its input at a line "--set").
i=0
for s in 'gas.density=-1' 'time.end=1e14' 'grid.cells=[100000,100000,100000]' 'output.directory=""' \
         'physics.effects=["gas_flow","gas_energy","particle_motion","contacts","drag"]' \
         'boundary.z_max.type="velocity_inlet"' 'arrangement.type="random"' 'classes.a.fraction=0.5'; do
  { cat "$here/tests/scenes/good/minimal.toml"; printf '\n--set\n%s\n' "$s"; } > "$seeds/scene/set_$i.toml"
  i=$((i + 1))
done
find "$here/tests" -name '*.csv' -exec cp -t "$seeds/csv" {} + 2>/dev/null || true
cp "$here"/fuzz/corpus/checkpoint/*.hbck "$seeds/checkpoint/"

status=0
for h in "${harnesses[@]}"; do
  corpus="$build/fuzz-corpus/$h" artifacts="$build/fuzz-artifacts/$h"
  mkdir -p "$corpus" "$artifacts"
  log="$build/fuzz-$h.log"
  max_len=16384
  [ "$h" = checkpoint ] && max_len=65536  # the seed checkpoints are about 16 kB
  set +e
  ( cd "$build" && ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1" \
      "./fuzz/fuzz_$h" -max_total_time="$secs" -max_len="$max_len" -timeout=20 -rss_limit_mb=4096 \
      -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" "$seeds/$h" ) >"$log" 2>&1
  rc=$?
  set -e
  runs="$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$' || echo '?')"
  found="$(find "$artifacts" -type f | wc -l)"
  echo "fuzz_$h: ${secs} s, ${runs} executions, exit ${rc}, ${found} crashing input(s) in $artifacts (log $log)"
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    status=1
    grep -E 'ERROR|SUMMARY|terminate|what\(\)' "$log" | head -5 || true
  fi
done
exit "$status"
