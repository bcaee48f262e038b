# Tutorial t07: pour, settle and measure the solid fraction of a random bed; write it for hotbed run (literate program).
add_executable(t07_packing t07_packing.cpp)
target_link_libraries(t07_packing PRIVATE CLI11::CLI11)
hotbed_link(t07_packing verification_dem_packing dem io core)
target_compile_definitions(t07_packing PRIVATE T07_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/packing.toml")
add_test(NAME tutorial_t07_packing COMMAND t07_packing --check --output t07-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t07_packing PROPERTIES LABELS "tutorial;verification" FIXTURES_SETUP t07_packed_bed)
# The settled bed the tutorial wrote, started by `hotbed run` itself (what the tutorial tells a student to do).
add_test(NAME tutorial_t07_packed_bed_runs COMMAND hotbed run t07-out/packed_bed.toml --set time.end=0.01 --output t07-out/packed-bed-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t07_packed_bed_runs PROPERTIES LABELS "tutorial" FIXTURES_REQUIRED t07_packed_bed)
