# The paper study (docs/paper_study.md): statistics, case discovery, and the shortened study itself.
hotbed_test(test_paper_stats SOURCES test_paper_stats.cpp COMPONENTS paper LABELS "unit;paper")

# The issue's "Done when": a shortened study of one case runs in CI-sized time; bubbles form (the
# bed voidage fluctuates) and the energy balance closes within 1 % (hotbed paper exits 1 if not).
hotbed_cli_test(paper_shortened_h05_u05 LABELS cli paper COMMAND paper --end-time 0.2 --cases H0W0.5_u0.5
  --scenes ${PROJECT_SOURCE_DIR}/scenes/paper/cases --output ${CMAKE_CURRENT_BINARY_DIR}/paper_smoke --force --jobs 1
  EXIT_CODE 0 REGEX "SHORTENED study(.|\n)*H0W0.5_u0.5: 0.20 s(.|\n)*fluctuates(.|\n)*within 1 %(.|\n)*all checks passed")
set_tests_properties(paper_shortened_h05_u05 PROPERTIES TIMEOUT 900)
hotbed_cli_test(paper_unknown_case LABELS cli paper unit COMMAND paper --cases H0W9_u0.5 --scenes ${PROJECT_SOURCE_DIR}/scenes/paper/cases
  --output ${CMAKE_CURRENT_BINARY_DIR}/paper_bad EXIT_CODE 2 REGEX "--cases.*H0W9_u0.5.*H0W0.5_u0.4")
hotbed_cli_test(paper_end_time_not_whole_steps LABELS cli paper unit COMMAND paper --end-time 0.00033 --cases H0W0.5_u0.5
  --scenes ${PROJECT_SOURCE_DIR}/scenes/paper/cases --output ${CMAKE_CURRENT_BINARY_DIR}/paper_bad EXIT_CODE 2 REGEX "--end-time.*whole number of steps")
