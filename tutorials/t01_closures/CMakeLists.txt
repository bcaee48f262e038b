# Tutorial t01: drag, Nusselt and conductivity closures side by side, at the scene's operating point.
add_executable(t01_closures t01_closures.cpp)
target_link_libraries(t01_closures PRIVATE CLI11::CLI11)
hotbed_link(t01_closures closures io core)
target_compile_definitions(t01_closures PRIVATE T01_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/closures.toml")
add_test(NAME tutorial_t01_closures COMMAND t01_closures --check --output t01-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t01_closures PROPERTIES LABELS "tutorial;unit;closures")
