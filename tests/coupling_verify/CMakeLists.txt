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
