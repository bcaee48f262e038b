# Tutorial t15: particles to grid, porosity (paper Eq. 3) and the mapping kernels; the lattice trap.
add_executable(t15_particles_to_grid t15_particles_to_grid.cpp)
target_link_libraries(t15_particles_to_grid PRIVATE CLI11::CLI11)
hotbed_link(t15_particles_to_grid coupling gas dem io core)
target_compile_definitions(t15_particles_to_grid PRIVATE T15_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/particles_to_grid.toml")
add_test(NAME tutorial_t15_particles_to_grid COMMAND t15_particles_to_grid --check --output t15-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t15_particles_to_grid PROPERTIES LABELS "tutorial;verification")
