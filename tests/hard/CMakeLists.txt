# Hard cases (the project's "hard cases stay numerically stable" ask): each asserts that a run stays
# bounded and conservative, or is stopped with a message naming the limit. Reduced sizes: CI runs them.
hotbed_test(test_hard_cases SOURCES test_hard_cases.cpp COMPONENTS verification_coupling LABELS "unit;hard;coupling")
target_include_directories(test_hard_cases PRIVATE ${PROJECT_BINARY_DIR}/verification/coupling)
hotbed_test(test_hard_dem SOURCES test_hard_dem.cpp COMPONENTS dem LABELS "unit;hard")
