# Tutorial t02: the paper's heated fixed bed (Figs. 1-2), the exact solution against the method of lines.
add_executable(t02_fixed_bed t02_fixed_bed.cpp)
target_link_libraries(t02_fixed_bed PRIVATE CLI11::CLI11)
hotbed_link(t02_fixed_bed fixed_bed closures io core)
target_compile_definitions(t02_fixed_bed PRIVATE T02_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/fixed_bed.toml")
add_test(NAME tutorial_t02_fixed_bed COMMAND t02_fixed_bed --check --output t02-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t02_fixed_bed PROPERTIES LABELS "tutorial;verification")
