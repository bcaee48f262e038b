# Benchmarks (speed lives here, never in tests). The component feeds `hotbed bench`; the
# standalone hotbed_bench_dem builds with the DEM alone (for profiling: valgrind --tool=callgrind).
# bench/liggghts/ holds the LIGGGHTS side-by-side scripts (not built).
hotbed_component(bench DIRS . DEPS core io dem)
add_executable(hotbed_bench_dem bench_dem_main/main.cpp)
target_include_directories(hotbed_bench_dem PRIVATE ${PROJECT_SOURCE_DIR})
hotbed_link(hotbed_bench_dem bench)
set_target_properties(hotbed_bench_dem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# `hotbed bench cfd-dem` (docs/bench_cfd_dem.md): the coupled paper bed against the DEM alone,
# through lib/sim. A component of its own, so that hotbed_bench_dem stays free of lib/sim. The
# paper scene is embedded so that the benchmark works from any directory.
hotbed_component(bench_cfd_dem DIRS cfd_dem DEPS core sim)
set(paper_scene ${PROJECT_SOURCE_DIR}/scenes/paper/bubbling_h05_u05.toml)
file(READ ${paper_scene} HOTBED_PAPER_BUBBLING_SCENE)
configure_file(cfd_dem/paper_scene.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/bench_paper_scene.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${paper_scene})
target_include_directories(hotbed_bench_cfd_dem PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# Smoke tests of the command at a tiny size (10 gas steps = 200 DEM steps of each run; a few
# seconds), run from the build tree to show that the embedded scene needs no source directory.
hotbed_cli_test(cli_bench_cfd_dem_smoke LABELS cli bench
  COMMAND bench cfd-dem --end-time 0.002 --format json
  REGEX "\"benchmark\": \"cfd-dem\".*\"particles\": 37225.*\"gas_steps\": 10.*\"dem_steps\": 200.*\"coupled\".*\"particle_steps_per_s\".*\"dem_alone\".*\"particle_steps_per_s\".*\"ratio_wall\".*\"ratio_cpu\"")
hotbed_cli_test(cli_bench_cfd_dem_text LABELS cli bench
  COMMAND bench cfd-dem --end-time 0.0006 --segment 0.0002
  REGEX "3 gas steps.*60 DEM steps.*particle-steps/s.*ratio coupled / DEM alone")
hotbed_cli_test(cli_bench_cfd_dem_no_gas LABELS cli bench
  COMMAND bench cfd-dem --end-time 0.002 --set "physics.effects=[\"particle_motion\", \"gravity\"]"
  EXIT_CODE 2 REGEX "physics\\.effects.*gas_flow and particle_motion")
hotbed_cli_test(cli_bench_cfd_dem_short LABELS cli bench
  COMMAND bench cfd-dem --end-time 0.00001 EXIT_CODE 2 REGEX "end-time.*half a gas step")
hotbed_cli_test(cli_bench_cfd_dem_missing_scene LABELS cli bench
  COMMAND bench cfd-dem --scene no_such_scene.toml EXIT_CODE 2 REGEX "no_such_scene")
