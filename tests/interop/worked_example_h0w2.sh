#!/bin/sh
# The worked example of docs/scale-out.md (not in CI: a few minutes of two cores): the paper's
# H0/W = 2 bed (scenes/paper/cases/H0W2_u0.5.toml, 148,900 particles) exported to LIGGGHTS, run on
# 2 MPI ranks for STEPS steps (default 2,000 = 0.02 s), brought back into hotbed with the
# liggghts_dump arrangement, checked by `hotbed scene check` and continued by a short `hotbed run`
# with the gas. Prints the times and the load (uptime) as it goes.
#   tests/interop/worked_example_h0w2.sh [OUT]        (from the repository root; OUT default
#                                                      hotbed-out/scale-out-h0w2)
#   HOTBED=build/hotbed STEPS=2000 RUN_END=0.002 tests/interop/worked_example_h0w2.sh
set -e
root=$(pwd)
HOTBED=${HOTBED:-$root/build/hotbed}
STEPS=${STEPS:-2000}
RUN_END=${RUN_END:-0.002}
out=${1:-hotbed-out/scale-out-h0w2}
case "$out" in /*) ;; *) out="$root/$out" ;; esac
scene="$root/scenes/paper/cases/H0W2_u0.5.toml"
mkdir -p "$out"

stamp() { echo "== $* ($(date -u +%H:%M:%S) UTC; load: $(uptime | sed 's/.*load average: //'))"; }

stamp "export"
/usr/bin/time -f "export: %e s wall" "$HOTBED" export liggghts "$scene" "$out/liggghts" --overwrite

stamp "LIGGGHTS on 2 ranks, $STEPS steps"
cd "$out/liggghts"
/usr/bin/time -o time.liggghts -f "LIGGGHTS: %e s wall, %U s user (both ranks)" \
  mpirun --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1 -np 2 \
  liggghts -in in.hotbed -var nsteps "$STEPS" -var dumpevery "$STEPS" -var px 2 -var py 1 -var pz 1 \
  -log log.liggghts > screen.liggghts 2>&1
cat time.liggghts
grep -E "MPI processor grid|Loop time|^ +[0-9]+ +[0-9]+ " log.liggghts | tail -6
cd "$root"

stamp "back into hotbed"
cat > "$out/back.toml" <<EOF
# The H0/W = 2 bed as LIGGGHTS left it after $STEPS steps (tests/interop/worked_example_h0w2.sh).
[scene]
base = "$scene"
name = "paper_H0W2_u0.5_from_liggghts"

[arrangement]
type = "liggghts_dump"
file = "liggghts/dump.hotbed"
timestep = -1
max_overlap = 3.0e-5    # the compressed lattice columns overlap by up to ~2 % of d (1.6-2e-5 m measured)

[output]
directory = "$out/back-run"
interval = 0.001
vtk = false
figures = false
EOF
/usr/bin/time -f "scene check: %e s wall" "$HOTBED" scene check "$out/back.toml"
stamp "hotbed run, time.end = $RUN_END s"
/usr/bin/time -f "hotbed run: %e s wall" "$HOTBED" run "$out/back.toml" --set time.end="$RUN_END" --set output.progress=false
stamp "done"
