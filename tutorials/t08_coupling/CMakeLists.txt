# Tutorial t08: the coupled CFD-DEM with heat — a settling particle, the paper's heated fixed bed, a bubbling bed
# (scene files settling.toml, fixed_bed.toml, bubbling.toml beside it).
add_executable(t08_coupling t08_coupling.cpp)
target_link_libraries(t08_coupling PRIVATE CLI11::CLI11)
hotbed_link(t08_coupling verification_coupling)
target_compile_definitions(t08_coupling PRIVATE T08_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_test(NAME tutorial_t08_coupling COMMAND t08_coupling --check --output t08-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t08_coupling PROPERTIES LABELS "tutorial;verification;coupling")
