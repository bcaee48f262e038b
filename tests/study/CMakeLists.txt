# `hotbed study` (docs/study.md): unit tests of the table, Pareto front and orders, and the command
# end to end on a tiny scene (empty column, 4-16 cells, 0.02 s per run).
hotbed_test(test_study SOURCES test_study.cpp COMPONENTS study LABELS unit study)

set(column ${PROJECT_SOURCE_DIR}/scenes/empty_column.toml)
set(small --set output.vtk=false --set output.figures=false --end-time 0.02)
function(study_test name)
  cmake_parse_arguments(ARG "" "EXPECT;REGEX;CHECK" "ARGS" ${ARGN})
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:hotbed> -DEXPECT=${ARG_EXPECT} "-DREGEX=${ARG_REGEX}"
            -DCHECK=${ARG_CHECK} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name} "-DARGS=${ARG_ARGS}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/study_expect.cmake
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "cli;study" TIMEOUT 60)
endfunction()

# Two keys make a grid of four runs; the CSV and JSON columns, the named reference, the Pareto flags.
study_test(study_two_keys EXPECT 0 CHECK two_keys
  ARGS ${column} "--vary=grid.cells=[4,1,10],[8,1,20]" --vary time.dt_gas=2e-3,1e-3 ${small}
       --metric final_gas.pressure_drop_Pa --format json)
# The observed order of a known case: the fixed-bed method-of-lines solver is second order.
study_test(study_verify_order EXPECT 0 CHECK verify_order ARGS --verify fixed_bed_vs_mol --quick --format json)
# A run that fails is reported in its row (exit code, last stderr line) and the study goes on.
study_test(study_failed_run_reported EXPECT 0 CHECK failed_run
  ARGS ${PROJECT_SOURCE_DIR}/scenes/paper/bubbling_h05_u05.toml "--set=domain.size=[0.004, 0.004, 0.004]"
       --set arrangement.count=0 "--set=coupling.kernel=\"centroid\"" "--set=physics.effects=[\"gas_flow\", \"porosity\"]"
       "--vary=grid.cells=[8,8,8],[2,2,2]" --end-time 2e-4 --metric final_gas.pressure_drop_Pa --format json)

# Bad input: exit 2 before any run starts (no output directory is made), the message naming the key.
study_test(study_bad_no_vary EXPECT 2 CHECK no_runs REGEX "'--vary'.*needs at least one --vary" ARGS ${column} ${small})
study_test(study_bad_unknown_key EXPECT 2 CHECK no_runs REGEX "--vary grid.cell'.*unknown scene key.*did you mean.*grid.cells"
  ARGS ${column} --vary grid.cell=1,2 ${small})
study_test(study_bad_value_refused EXPECT 2 CHECK no_runs
  REGEX "run_001 \\(time.dt_gas=-1e-3\\) is refused before any run starts.*.time.dt_gas. = -0.001.*allowed: \\(0, inf\\)"
  ARGS ${column} --vary time.dt_gas=1e-3,-1e-3 ${small})
study_test(study_bad_malformed_list EXPECT 2 CHECK no_runs REGEX "--vary grid.cells'.*unclosed quote or bracket"
  ARGS ${column} "--vary=grid.cells=[4,1,10],[8,1,20" ${small})
study_test(study_bad_empty_value EXPECT 2 CHECK no_runs REGEX "--vary time.dt_gas'.*empty value"
  ARGS ${column} --vary time.dt_gas=1e-3,,2e-3 ${small})
study_test(study_bad_metric EXPECT 2 CHECK no_runs
  REGEX "'--metric' = T_p_mean_K: is not a number.*allowed: one of:.*final_gas.pressure_drop_Pa"
  ARGS ${column} --vary time.dt_gas=2e-3,1e-3 --metric T_p_mean_K ${small})

# A derived metric (lib/study/derived.h) that the scene cannot give: refused before any run, naming
# the key it needs; an unknown derived name is refused with the list.
study_test(study_bad_derived_metric_no_ramp EXPECT 2 CHECK no_runs
  REGEX "boundary.z_min.ramp_time.*is needed by --metric derived.u_mf_m_per_s.*allowed: boundary.z_min.type = .velocity_inlet. with ramp_time > 0"
  ARGS ${PROJECT_SOURCE_DIR}/scenes/studies/min_fluidization.toml --set boundary.z_min.ramp_time=0
       --vary time.dt_gas=2e-4,1e-4 --metric derived.u_mf_m_per_s)
study_test(study_bad_derived_metric_unknown EXPECT 2 CHECK no_runs
  REGEX "'--metric' = derived.u_mf: is not a derived metric.*derived.u_mf_m_per_s, derived.u_mf_vs_drag"
  ARGS ${column} --vary time.dt_gas=2e-3,1e-3 --metric derived.u_mf ${small})
# The shipped settling study (docs/studies/settling.md) at a tiny size, 4 runs of about 0.2 s CPU:
# every run's terminal velocity within 1 % of the drag law's own, solved independently
# (docs/studies/drag_law_predictions.py terminal: 0.0244063604258 m/s).
study_test(study_settling_terminal EXPECT 0 CHECK settling
  ARGS ${PROJECT_SOURCE_DIR}/scenes/studies/settling.toml --vary coupling.kernel=centroid,trilinear
       --vary time.dt_gas=4e-3,2e-3 --set time.dt_dem=1e-3 --set output.figures=false --end-time 0.16
       --metric final_particles.max_speed_m_per_s --exact 0.0244063604258 --cost cpu --format json)
