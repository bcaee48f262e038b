# `hotbed run`: the main job and the effects pipeline, end to end on small versions of the scenes.
hotbed_cli_test(run_explain_default LABELS cli unit COMMAND run --explain EXIT_CODE 0
  REGEX "no gas grid is built")
hotbed_cli_test(run_default_small LABELS cli unit
  COMMAND run --set arrangement.count=2000 --end-time 0.005 --output run_default_small --format json
  EXIT_CODE 0 REGEX "\"particles\": 2000")
hotbed_cli_test(run_gas_energy_small LABELS cli unit
  COMMAND run ${PROJECT_SOURCE_DIR}/scenes/empty_column.toml --set grid.cells=[8,1,20]
          "--set=physics.effects=[\"gas_flow\",\"gravity\",\"gas_energy\"]" --end-time 0.02 --output run_gas_small --format json
  EXIT_CODE 0 REGEX "T_g_mean_K")
hotbed_cli_test(run_needs_prerequisite LABELS cli unit
  COMMAND run ${PROJECT_SOURCE_DIR}/scenes/empty_column.toml "--set=physics.effects=[\"gas_energy\"]"
  EXIT_CODE 2 REGEX "needs gas_flow")
hotbed_cli_test(run_interphase_heat_needs_energy LABELS cli unit
  COMMAND run "--set=physics.effects=[\"gas_flow\",\"particle_energy\",\"interphase_heat\"]"
  EXIT_CODE 2 REGEX "interphase_heat' needs gas_energy")
hotbed_cli_test(run_refuses_unstable_dem_step LABELS cli unit
  COMMAND run --set time.dt_dem=1e-3 --no-files EXIT_CODE 2 REGEX "Rayleigh")
hotbed_cli_test(run_missing_scene LABELS cli unit COMMAND run /nonexistent.toml EXIT_CODE 2 REGEX "cannot open")
