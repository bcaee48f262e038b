# The coupled verification cases (verification/coupling, docs/coupling.md) through `hotbed verify`:
# reduced size in CI (label verification), full size labelled long.
foreach(case coupling_settling coupling_packed_bed coupling_fixed_bed coupling_adiabatic_box
             coupling_periodic_momentum coupling_bubbling_smoke)
  hotbed_cli_test(verify_${case}_quick LABELS cli verification coupling
    COMMAND verify ${case} --quick --no-files --format json REGEX "\"pass\": true")
endforeach()
foreach(case coupling_settling coupling_packed_bed coupling_fixed_bed coupling_bubbling_smoke)
  hotbed_cli_test(verify_${case}_full LABELS cli verification coupling long
    COMMAND verify ${case} --no-files --format json REGEX "\"pass\": true")
endforeach()
# The ramp through a poured bed takes minutes even narrow (0.02 m: 9,306 particles, 7e4 DEM steps):
# both sizes are labelled long.
hotbed_cli_test(verify_coupling_min_fluidization_quick LABELS cli verification coupling long
  COMMAND verify coupling_min_fluidization --quick --no-files --format json REGEX "\"pass\": true")
hotbed_cli_test(verify_coupling_min_fluidization_full LABELS cli verification coupling long
  COMMAND verify coupling_min_fluidization --no-files --format json REGEX "\"pass\": true")
