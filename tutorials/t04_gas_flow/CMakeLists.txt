# Tutorial t04: plane Poiseuille flow with the gas solver, observed order and cost (literate program).
add_executable(t04_gas_flow t04_gas_flow.cpp)
target_link_libraries(t04_gas_flow PRIVATE CLI11::CLI11)
hotbed_link(t04_gas_flow gas io core)
target_compile_definitions(t04_gas_flow PRIVATE T04_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/gas_flow.toml")
add_test(NAME tutorial_t04_gas_flow COMMAND t04_gas_flow --check --output t04-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t04_gas_flow PROPERTIES LABELS "tutorial;verification")
