# Tutorial t05: a temperature front in a packed column, upwind against TVD (gas energy, paper Eqs. 6-7).
add_executable(t05_gas_energy t05_gas_energy.cpp)
target_link_libraries(t05_gas_energy PRIVATE CLI11::CLI11 GSL::gsl)
hotbed_link(t05_gas_energy thermal gas grid core io)
target_compile_definitions(t05_gas_energy PRIVATE T05_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/front.toml")
add_test(NAME tutorial_t05_gas_energy COMMAND t05_gas_energy --check --output t05-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t05_gas_energy PROPERTIES LABELS "tutorial;verification")
