# hotbed_dem: particles, contact laws, walls, neighbour search, integration (docs/dem.md).
# Globs every .cpp here, so the arrangement files (lib/dem/arrangement*.cpp) are included.
hotbed_component(dem DIRS . DEPS core io)

# The contact loop is arithmetic-bound (square roots, divisions, 3-vectors): compiling the DEM for
# the build machine's instruction set (AVX2/FMA where present) measured +30 % particle-steps/s on
# the benchmark bed (docs/dem.md, "Speed"). Turn off for binaries that must run on other CPUs.
# sqrt without errno (hotbed never reads errno): the square roots of the contact kernel become
# SIMD instructions instead of a call guarded for negative arguments (same IEEE results).
target_compile_options(hotbed_dem PRIVATE -fno-math-errno)
option(HOTBED_DEM_NATIVE "compile lib/dem with -march=native" ON)
if(HOTBED_DEM_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native HOTBED_HAVE_MARCH_NATIVE)
  if(HOTBED_HAVE_MARCH_NATIVE)
    target_compile_options(hotbed_dem PRIVATE -march=native)
  endif()
endif()

# Threads (docs/performance.md): the contact, integration and neighbour loops are OpenMP loops,
# from the compiler (GCC's libgomp). Without OpenMP they run serially and --threads accepts only 1.
option(HOTBED_OPENMP "use OpenMP threads in the DEM" ON)
if(HOTBED_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    # compiled with OpenMP here only (the pragmas live in lib/dem); every target that links the
    # DEM links the OpenMP runtime with it
    target_compile_options(hotbed_dem PRIVATE ${OpenMP_CXX_FLAGS})
    target_link_libraries(hotbed_dem INTERFACE ${OpenMP_CXX_LIBRARIES})
  endif()
endif()
