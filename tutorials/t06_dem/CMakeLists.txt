# Tutorial t06: DEM collisions — restitution sweep for both contact laws, and what the time step costs.
add_executable(t06_dem t06_dem.cpp)
target_link_libraries(t06_dem PRIVATE CLI11::CLI11)
hotbed_link(t06_dem dem io core)
target_compile_definitions(t06_dem PRIVATE T06_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/collisions.toml")
add_test(NAME tutorial_t06_dem COMMAND t06_dem --check --output t06-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t06_dem PROPERTIES LABELS "tutorial;verification")
