# Tutorial t16: a frozen packed bed of the paper's particles — pressure gradient against U for two drag laws,
# Ergun's equation written out, u_mf and how it depends on the voidage.
add_executable(t16_porous_bed t16_porous_bed.cpp)
target_link_libraries(t16_porous_bed PRIVATE CLI11::CLI11)
hotbed_link(t16_porous_bed sim io core)
target_compile_definitions(t16_porous_bed PRIVATE T16_SCENE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/porous_bed.toml")
add_test(NAME tutorial_t16_porous_bed COMMAND t16_porous_bed --check --output t16-out
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorial_t16_porous_bed PROPERTIES LABELS "tutorial;verification;coupling")
