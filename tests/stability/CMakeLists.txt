# The stability limits of `hotbed run --explain` (lib/sim/stability.h, docs/stability.md): the paper
# scene's numbers against hand computation, and agreement with what the run refuses.
hotbed_test(test_stability SOURCES test_stability.cpp COMPONENTS sim LABELS unit)
hotbed_cli_test(run_explain_stability_paper LABELS cli unit
  COMMAND run ${PROJECT_SOURCE_DIR}/scenes/paper/bubbling_h05_u05.toml --explain
  REGEX "stability limits.*dem_rayleigh +time.dt_dem +1e-05 s +limit 2.047e-05 s margin 2.047 +enforced.*dem_hertz_contact.*advisory.*gas_flow_start.*gas_cfl_bed.*gas_cfl_bubbles.*gas_energy_cfl_bed.*particle_momentum_response.*particle_thermal_relaxation.*gas_thermal_relaxation")
hotbed_cli_test(run_explain_stability_paper_json LABELS cli unit
  COMMAND run ${PROJECT_SOURCE_DIR}/scenes/paper/bubbling_h05_u05.toml --explain --format json
  REGEX "\"stability_limits\": \\[.*\"name\": \"dem_rayleigh\".*\"enforced\": true")
