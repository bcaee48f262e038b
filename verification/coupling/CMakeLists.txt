# hotbed_verification_coupling: the coupled CFD-DEM against independent values (docs/coupling.md,
# `hotbed verify --category coupling`).
hotbed_component(verification_coupling DIRS . DEPS core io sim coupling closures fixed_bed verification_common)

# The paper's bubbling scene is compiled in, so the smoke case runs from any directory.
file(READ ${PROJECT_SOURCE_DIR}/scenes/paper/bubbling_h05_u05.toml HOTBED_PAPER_BUBBLING_SCENE)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/hotbed_paper_scene.h.tmp
  "// generated from scenes/paper/bubbling_h05_u05.toml\n#pragma once\ninline constexpr const char* kPaperBubblingScene = R\"hotbed_scene(${HOTBED_PAPER_BUBBLING_SCENE})hotbed_scene\";\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/hotbed_paper_scene.h.tmp ${CMAKE_CURRENT_BINARY_DIR}/hotbed_paper_scene.h COPYONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/paper/bubbling_h05_u05.toml)
target_include_directories(hotbed_verification_coupling PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
