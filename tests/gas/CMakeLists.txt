hotbed_test(test_grid SOURCES test_grid.cpp COMPONENTS grid LABELS unit)
hotbed_test(test_gas_solver SOURCES test_gas_solver.cpp COMPONENTS gas mms sim LABELS unit)
hotbed_test(test_gas_verification SOURCES test_gas_verification.cpp COMPONENTS mms LABELS verification TIMEOUT 600)
hotbed_test(test_empty_column SOURCES test_empty_column.cpp COMPONENTS mms sim LABELS verification TIMEOUT 600)
hotbed_test(test_empty_column_long SOURCES test_empty_column.cpp COMPONENTS mms sim LABELS long ARGS -- --full TIMEOUT 3600)
hotbed_cli_test(cli_verify_porous_uniform_flow LABELS cli verification
  COMMAND verify porous_uniform_flow --quick --no-files --format json REGEX "\"pass\": true")
hotbed_cli_test(cli_verify_lists_gas_cases LABELS cli unit
  COMMAND verify list REGEX "mms_flow_dt.*mms_flow_steady.*mms_flow_steady_lowvisc.*mms_flow_steady_upwind.*mms_flow_transient.*poiseuille_plane.*porous_uniform_flow")
