# Tutorial t00: scene files: what a scene says, how it is checked, what runs.
add_executable(t00_scene_files t00_scene_files.cpp)
target_link_libraries(t00_scene_files PRIVATE CLI11::CLI11)
hotbed_link(t00_scene_files sim io core)
target_compile_definitions(t00_scene_files PRIVATE T00_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/my_scene.toml")
add_test(NAME tutorial_t00_scene_files COMMAND t00_scene_files --check --output t00-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t00_scene_files PROPERTIES LABELS "tutorial;unit")
