# Tutorial t14: particle energy with heat production (paper Eq. 11) against its closed form.
add_executable(t14_particle_energy t14_particle_energy.cpp)
target_link_libraries(t14_particle_energy PRIVATE CLI11::CLI11)
hotbed_link(t14_particle_energy sim closures io core)
target_compile_definitions(t14_particle_energy PRIVATE T14_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/particle_energy.toml")
add_test(NAME tutorial_t14_particle_energy COMMAND t14_particle_energy --check --output t14-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t14_particle_energy PROPERTIES LABELS "tutorial;verification")
