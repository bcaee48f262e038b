# Bad input (issue 10, items 1 and 3): output goes only where the user said, and everything that
# can be known before the first step is checked before it, the same way by `scene check` and `run`.
# Each test asserts the exit code and the words that matter (the key or option, the limit).
hotbed_test(test_bad_input SOURCES test_bad_input.cpp COMPONENTS core io sim LABELS unit)

set(good ${PROJECT_SOURCE_DIR}/tests/scenes/good/minimal.toml)
set(fixed_bed_scene ${PROJECT_SOURCE_DIR}/scenes/fixed_bed_paper.toml)
# The DEM-only settling bed (one step = time.dt_dem), which was the default scene.
set(settling ${PROJECT_SOURCE_DIR}/scenes/settling_h05.toml)

# 1a. An empty output directory is refused (exit 2), naming the key or option and what is allowed.
hotbed_cli_test(bad_output_directory_empty_check LABELS cli unit
  COMMAND scene check ${good} "--set=output.directory=\"\""
  EXIT_CODE 2 REGEX "output\\.directory.*is empty.*allowed: a directory path")
hotbed_cli_test(bad_output_directory_empty_run LABELS cli unit
  COMMAND run ${settling} "--set=output.directory=\"\"" --end-time 1e-5
  EXIT_CODE 2 REGEX "output\\.directory.*is empty.*allowed: a directory path")
function(empty_arg_test name)
  cmake_parse_arguments(ARG "" "REGEX" "PRE;POST" ${ARGN})
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:hotbed> -DEXPECT=2 "-DREGEX=${ARG_REGEX}"
            "-DPRE=${ARG_PRE}" "-DPOST=${ARG_POST}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_empty_arg.cmake
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "cli;unit")
endfunction()
empty_arg_test(bad_output_option_empty_run PRE run ${settling} --end-time 1e-5 --output
  REGEX "'--output' = \"\": is empty.*allowed: a directory path")
empty_arg_test(bad_output_option_empty_fixed_bed PRE fixed-bed ${fixed_bed_scene} --output
  REGEX "'--output' = \"\": is empty.*allowed: a directory path")
empty_arg_test(bad_output_option_empty_tolerance_study PRE fixed-bed --tolerance-study --output
  REGEX "'--output' = \"\": is empty.*allowed: a directory path")
empty_arg_test(bad_report_option_empty_verify PRE verify fixed_bed_vs_mol --quick --report
  REGEX "'--(report|output)' = \"\": is empty.*allowed: a directory path")

# 1b. A file name built from scene text is one safe name: a fixed-bed scene named ../../x writes
# inside --output.
hotbed_cli_test(bad_scene_name_path_escape_fixed_bed LABELS cli unit
  COMMAND fixed-bed ${fixed_bed_scene} "--set=scene.name=\"../../x\"" --output fixed_bed_escape
  EXIT_CODE 0 REGEX "files: fixed_bed_escape/_\\._\\.\\._x_profiles\\.csv, fixed_bed_escape/_\\._\\.\\._x_profiles\\.png")

# 1c. A reused output directory holds no stale snapshots from an earlier run.
add_test(NAME bad_output_stale_snapshots
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:hotbed> -DSCENE=${settling} -DDIR=${CMAKE_CURRENT_BINARY_DIR}/stale_snapshots
          -P ${CMAKE_CURRENT_SOURCE_DIR}/stale_snapshots.cmake)
set_tests_properties(bad_output_stale_snapshots PROPERTIES LABELS "cli;unit")

# 3. The outer step count (time.end / step; the step is time.dt_gas with gas_flow, else
# time.dt_dem): finite and fits in a long, at least one step, a whole number of steps.
hotbed_cli_test(bad_steps_overflow_check LABELS cli unit
  COMMAND scene check ${good} --set time.end=1e14
  EXIT_CODE 2 REGEX "time\\.end.*1e\\+19 steps.*time\\.dt_dem = 1e-05 s.*9223372036854775807")
hotbed_cli_test(bad_steps_overflow_run LABELS cli unit
  COMMAND run ${settling} --set time.end=1e14 --no-files
  EXIT_CODE 2 REGEX "time\\.end.*1e\\+19 steps.*9223372036854775807")
hotbed_cli_test(bad_steps_overflow_end_time_option LABELS cli unit
  COMMAND run ${settling} --end-time 1e14 --no-files
  EXIT_CODE 2 REGEX "--end-time.*1e\\+19 steps.*9223372036854775807")
hotbed_cli_test(bad_steps_overflow_gas_step LABELS cli unit
  COMMAND scene check ${PROJECT_SOURCE_DIR}/scenes/empty_column.toml --set time.end=1e16
  EXIT_CODE 2 REGEX "time\\.end.*1e\\+19 steps.*time\\.dt_gas = 0\\.001 s.*9223372036854775807")
hotbed_cli_test(bad_end_below_one_step_check LABELS cli unit
  COMMAND scene check ${good} --set time.end=1e-6
  EXIT_CODE 2 REGEX "time\\.end.*shorter than one step.*time\\.dt_dem = 1e-05 s.*>= 1e-05 s")
hotbed_cli_test(bad_end_below_one_step_end_time_option LABELS cli unit
  COMMAND run ${settling} --end-time 1e-6 --no-files
  EXIT_CODE 2 REGEX "--end-time.*shorter than one step.*>= 1e-05 s")
hotbed_cli_test(bad_end_not_whole_steps_check LABELS cli unit
  COMMAND scene check ${good} --set time.end=0.0012345
  EXIT_CODE 2 REGEX "time\\.end.*not a whole number of steps.*123\\.45 steps.*0\\.00123 s or 0\\.00124 s")
hotbed_cli_test(bad_end_not_whole_steps_gas LABELS cli unit
  COMMAND scene check ${PROJECT_SOURCE_DIR}/scenes/empty_column.toml --set time.end=0.0025
  EXIT_CODE 2 REGEX "time\\.end.*2\\.5 steps.*time\\.dt_gas = 0\\.001 s.*0\\.002 s or 0\\.003 s")
hotbed_cli_test(bad_end_not_whole_steps_end_time_option LABELS cli unit
  COMMAND run ${settling} --end-time 1.55e-5 --no-files
  EXIT_CODE 2 REGEX "--end-time.*not a whole number of steps.*1e-05 s or 2e-05 s")

# The bad-input corpus (issue 10 item 7): tests/bad_input/corpus/<class>.cases, one CTest per case,
# run by run_case.sh (bash only); the format is in tests/bad_input/corpus/README.md.
file(GLOB corpus_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*.cases)
foreach(f IN LISTS corpus_files)
  get_filename_component(group ${f} NAME_WE)
  file(STRINGS ${f} case_lines REGEX "^case +[A-Za-z0-9_]+ *$")
  foreach(l IN LISTS case_lines)
    string(REGEX REPLACE "^case +([A-Za-z0-9_]+) *$" "\\1" case_name "${l}")
    add_test(NAME corpus_${group}_${case_name}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:hotbed> ${PROJECT_SOURCE_DIR} ${f}
              ${case_name} ${CMAKE_CURRENT_BINARY_DIR}/corpus)
    set_tests_properties(corpus_${group}_${case_name} PROPERTIES LABELS "cli;unit;bad_input" TIMEOUT 120
                          SKIP_RETURN_CODE 77)  # run_case.sh: a case that cannot run in this build
  endforeach()
endforeach()

# 3. A gas step that the gas solver refuses on the field its first step starts from (the mapped
# porosity raises the inlet's interstitial velocity to U / eps) is refused before the run, by
# `scene check` as by `run`: the small bed of tutorial t17 at 240 DEM steps per gas step (until
# 22 Dec 2026 `scene check` passed it and `run` refused it inside its first step).
set(t17_bed ${PROJECT_SOURCE_DIR}/tutorials/t17_substepping/small_bed.toml)
hotbed_cli_test(bad_gas_step_on_the_mapped_bed_check LABELS cli unit
  COMMAND scene check ${t17_bed} --set time.dt_gas=2.4e-3 --set time.end=0.1488
  EXIT_CODE 2 REGEX "time\\.dt_gas.*exceeds the gas convection-diffusion limit.*0\\.002335 s")
hotbed_cli_test(bad_gas_step_on_the_mapped_bed_run LABELS cli unit
  COMMAND run ${t17_bed} --set time.dt_gas=2.4e-3 --set time.end=0.1488 --no-files
  EXIT_CODE 2 REGEX "time\\.dt_gas.*exceeds the gas convection-diffusion limit.*0\\.002335 s")
