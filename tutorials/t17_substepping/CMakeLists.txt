# Tutorial t17: gas / DEM sub-stepping — a settling sphere and a small bubbling bed against the number of
# DEM steps per gas step: error, CPU time, the stability limits that refuse a larger gas step.
add_executable(t17_substepping t17_substepping.cpp)
target_link_libraries(t17_substepping PRIVATE CLI11::CLI11)
hotbed_link(t17_substepping verification_coupling sim io core)
target_include_directories(t17_substepping PRIVATE ${PROJECT_BINARY_DIR}/verification/coupling)
target_compile_definitions(t17_substepping PRIVATE T17_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/small_bed.toml"
                                                   T17_SETTLING_FILE="${CMAKE_CURRENT_SOURCE_DIR}/settling.toml")
add_test(NAME tutorial_t17_substepping COMMAND t17_substepping --check --output t17-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t17_substepping PROPERTIES LABELS "tutorial;verification;coupling")
