# Gas-particle coupling: the particle-to-grid kernels (conservation, transpose, the layering trap)
# and the effects pipeline of lib/sim (zero coupling, call counts, DEM state access, momentum and
# energy exchanged between the phases). `ctest -L coupling` runs both.
hotbed_test(test_coupling_kernels SOURCES test_coupling_kernels.cpp COMPONENTS coupling LABELS unit coupling)
hotbed_test(test_coupling_pipeline SOURCES test_coupling_pipeline.cpp COMPONENTS sim LABELS unit coupling)
# Scene keys of the coupling change what runs: coupling.smoothing_length, boundary.*.ramp_time.
hotbed_test(test_coupling_scene_keys SOURCES test_coupling_scene_keys.cpp COMPONENTS sim LABELS unit coupling)
