# Tutorial t03: the ideal-mixing equilibrium calculator (paper Eqs. 15-16) and the paper's Table 5.
add_executable(t03_equilibrium t03_equilibrium.cpp)
target_link_libraries(t03_equilibrium PRIVATE CLI11::CLI11)
hotbed_link(t03_equilibrium equilibrium closures io core)
target_compile_definitions(t03_equilibrium PRIVATE T03_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/equilibrium.toml")
add_test(NAME tutorial_t03_equilibrium COMMAND t03_equilibrium --check --output t03-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t03_equilibrium PROPERTIES LABELS "tutorial;verification")
