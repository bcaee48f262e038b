# hotbed <-> LIGGGHTS (docs/scale-out.md): the dump reader and the exporter (label unit), and the
# comparison with LIGGGHTS itself (label interop; needs liggghts and, for interop_pour_mpi2, mpirun from
# openmpi-bin: scripts/install-deps.sh installs both). interop_pour_mpi2 exits 77 (skipped, with a
# message) only when mpirun is missing or cannot start two ranks.
hotbed_test(test_interop_unit SOURCES test_interop.cpp COMPONENTS interop LABELS unit
            ARGS --run_test=dump_reader,export_deck)
add_test(NAME interop_roundtrip COMMAND test_interop_unit --run_test=roundtrip
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
foreach(t lattice_serial lattice_hooke_no_rotation_serial pour_serial pour_mpi2)
  add_test(NAME interop_${t} COMMAND test_interop_unit --run_test=settle/${t}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
set_tests_properties(interop_roundtrip interop_lattice_serial interop_lattice_hooke_no_rotation_serial
                     interop_pour_serial interop_pour_mpi2
                     PROPERTIES LABELS "interop" TIMEOUT 600)
set_tests_properties(interop_pour_mpi2 PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2)

# The command line: an export that cannot be faithful is refused with exit code 2.
hotbed_cli_test(cli_export_liggghts_refused LABELS cli unit
  COMMAND export liggghts ${CMAKE_CURRENT_SOURCE_DIR}/data/settle_small.toml ${CMAKE_CURRENT_BINARY_DIR}/refused_export
          --set dem.planes.tilted.point=[0,0,0.001] --set dem.planes.tilted.normal=[0,1,1]
  EXIT_CODE 2 REGEX "plane wall 'tilted' is not perpendicular to an axis")

# hotbed -> OpenFOAM DPMFoam (docs/scale-out.md): the exporter (label unit) and DPMFoam itself
# (label interop; needs Debian's openfoam package, and mpirun for interop_dpmfoam_fixed_bed_mpi2).
# Without DPMFoam / blockMesh the interop tests exit 77 (skipped, with a message).
hotbed_test(test_openfoam_unit SOURCES test_openfoam.cpp COMPONENTS interop LABELS unit
            ARGS --run_test=export_case,mapping)
foreach(t fixed_bed_serial fixed_bed_mpi2 moving_bed_runs)
  add_test(NAME interop_dpmfoam_${t} COMMAND test_openfoam_unit --run_test=dpmfoam/${t}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(interop_dpmfoam_${t} PROPERTIES LABELS "interop" TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()
set_tests_properties(interop_dpmfoam_fixed_bed_mpi2 PROPERTIES PROCESSORS 2)

hotbed_cli_test(cli_export_openfoam_no_gas LABELS cli unit
  COMMAND export openfoam ${CMAKE_CURRENT_SOURCE_DIR}/data/settle_small.toml ${CMAKE_CURRENT_BINARY_DIR}/no_gas_export
  EXIT_CODE 2 REGEX "the scene has no gas")
hotbed_cli_test(cli_export_openfoam_bad_scene LABELS cli unit
  COMMAND export openfoam ${CMAKE_CURRENT_SOURCE_DIR}/data/no_such_scene.toml ${CMAKE_CURRENT_BINARY_DIR}/bad_scene_export
  EXIT_CODE 2 REGEX "no_such_scene.toml")
hotbed_cli_test(cli_export_openfoam_bad_value LABELS cli unit
  COMMAND export openfoam ${CMAKE_CURRENT_SOURCE_DIR}/data/fixed_bed_small.toml ${CMAKE_CURRENT_BINARY_DIR}/bad_value_export
          --set grid.cells=[0,2,20]
  EXIT_CODE 2 REGEX "grid.cells")
