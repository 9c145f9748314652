# PERI_SHALE: bond-based peridynamics for layered rock, as a LAMMPS package.
#
# Builds, from one list of package sources:
#   lmp / liblammps   LAMMPS with PERI, PERI_SHALE, PLUGIN, OPENMP, MPI, PNG/JPEG/GZIP
#   peri_shaleplugin.so   the same styles as a plugin for `plugin load`
#   lmp_plain         (tests only) LAMMPS with PERI and PLUGIN but without PERI_SHALE,
#                     to prove that the plugin works in a LAMMPS it was not built into
cmake_minimum_required(VERSION 3.18)
project(peri_shale VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PERI_SHALE_TESTS "Build the PERI_SHALE test suite" ON)
option(PERI_SHALE_PLUGIN "Build PERI_SHALE as a LAMMPS plugin too" ON)
option(PERI_SHALE_PLAIN_LAMMPS "Build a second LAMMPS without PERI_SHALE for the plugin test" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  message(STATUS "PERI_SHALE: compiling through ${CCACHE_PROGRAM}")
endif()

include(cmake/PeriShaleLammpsSource.cmake)

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# ---------------------------------------------------------------------------
# LAMMPS itself: only what the package uses.
# ---------------------------------------------------------------------------
set(BUILD_MPI ON CACHE BOOL "" FORCE)
set(BUILD_OMP ON CACHE BOOL "" FORCE)
set(PKG_PERI ON CACHE BOOL "" FORCE)
set(PKG_PLUGIN ON CACHE BOOL "" FORCE)
set(PKG_OPENMP ON CACHE BOOL "" FORCE)
# LAMMPS's fix harness (tests/force-styles) defines a molecular force field
# (harmonic bonds and angles, atom style full) before the fix under test
if(PERI_SHALE_TESTS)
  set(PKG_MOLECULE ON CACHE BOOL "" FORCE)
endif()
set(WITH_PNG ON CACHE BOOL "" FORCE)
set(WITH_JPEG ON CACHE BOOL "" FORCE)
set(WITH_GZIP ON CACHE BOOL "" FORCE)
set(WITH_FFMPEG OFF CACHE BOOL "" FORCE)
set(BUILD_TOOLS OFF CACHE BOOL "" FORCE)
set(BUILD_LAMMPS_GUI OFF CACHE BOOL "" FORCE)
set(BUILD_DOC OFF CACHE BOOL "" FORCE)
set(DOWNLOAD_POTENTIALS OFF CACHE BOOL "" FORCE)
set(ENABLE_TESTING OFF CACHE BOOL "" FORCE)

add_subdirectory(${LAMMPS_SOURCE_DIR}/cmake ${CMAKE_BINARY_DIR}/lammps)
set(LAMMPS_STYLES_DIR ${CMAKE_BINARY_DIR}/lammps/styles)

# ---------------------------------------------------------------------------
# The package, built into liblammps
# ---------------------------------------------------------------------------
set(PERI_SHALE_DIR ${PROJECT_SOURCE_DIR}/src/PERI_SHALE)
file(GLOB PERI_SHALE_SOURCES CONFIGURE_DEPENDS ${PERI_SHALE_DIR}/[^.]*.cpp)
list(REMOVE_ITEM PERI_SHALE_SOURCES ${PERI_SHALE_DIR}/peri_shale_plugin.cpp)
# the OpenMP style needs LAMMPS's OPENMP package (built here, not assumed in
# a LAMMPS that loads the plugin)
set(PERI_SHALE_OMP_SOURCES ${PERI_SHALE_DIR}/pair_peri_shale_omp.cpp)
list(REMOVE_ITEM PERI_SHALE_SOURCES ${PERI_SHALE_OMP_SOURCES})
# sources that need no LAMMPS header (unit-tested on their own)
set(PERI_SHALE_PURE_SOURCES ${PERI_SHALE_DIR}/peri_shale_physics.cpp
                            ${PERI_SHALE_DIR}/peri_shale_numerics.cpp
                            ${PERI_SHALE_DIR}/peri_shale_material.cpp
                            ${PERI_SHALE_DIR}/peri_shale_geometry.cpp
                            ${PERI_SHALE_DIR}/peri_shale_cracks.cpp
                            ${PERI_SHALE_DIR}/peri_shale_strain.cpp
                            ${PERI_SHALE_DIR}/peri_shale_bond_rows.cpp
                            ${PERI_SHALE_DIR}/peri_shale_bond_blocks.cpp
                            ${PERI_SHALE_DIR}/peri_shale_bond_blocks_avx2.cpp
                            ${PERI_SHALE_DIR}/peri_shale_bond_blocks_avx512.cpp
                            ${PERI_SHALE_DIR}/peri_shale_lattice_blocks.cpp
                            ${PERI_SHALE_DIR}/peri_shale_bedding.cpp
                            ${PERI_SHALE_DIR}/peri_shale_bond_model.cpp
                            ${PERI_SHALE_DIR}/peri_shale_bond_store.cpp
                            ${PERI_SHALE_DIR}/peri_shale_entry_constants.cpp
                            ${PERI_SHALE_DIR}/peri_shale_record.cpp
                            ${PERI_SHALE_DIR}/peri_shale_pair_record.cpp
                            ${PERI_SHALE_DIR}/peri_shale_family_record.cpp
                            ${PERI_SHALE_DIR}/peri_shale_row_constants.cpp
                            ${PERI_SHALE_DIR}/peri_shale_pair_input.cpp
                            ${PERI_SHALE_DIR}/peri_shale_pair_checks.cpp
                            ${PERI_SHALE_DIR}/peri_shale_pair_report.cpp
                            ${PERI_SHALE_DIR}/peri_shale_fluid.cpp
                            ${PERI_SHALE_DIR}/peri_shale_softening.cpp
                            ${PERI_SHALE_DIR}/peri_shale_weibull.cpp
                            ${PERI_SHALE_DIR}/peri_shale_lattice_calibration.cpp
                            ${PERI_SHALE_DIR}/peri_shale_surface.cpp
                            ${PERI_SHALE_DIR}/peri_shale_lps.cpp
                            ${PERI_SHALE_DIR}/peri_shale_state_rows.cpp)
# the vectorised bond rows: no fused multiply-add (every runtime clone rounds
# as the baseline does, bitwise) and a sqrt without errno (so it vectorises);
# source properties are per directory: set for the directory of each target
# that compiles the file (liblammps is LAMMPS's cmake/ folder's; the plugin
# and the unit tests set them where they are defined)
set(PERI_SHALE_ROW_FLAGS -ffp-contract=off -fno-math-errno -fno-trapping-math)
# the bond blocks: the same flags, and one file per instruction set with its
# own (the dispatcher picks the widest the CPU has; elsewhere than x86-64
# with GCC or Clang those files hold the generic code)
set(PERI_SHALE_KERNEL_FLAGS_default ${PERI_SHALE_ROW_FLAGS})
set(PERI_SHALE_KERNEL_FLAGS_avx2 ${PERI_SHALE_ROW_FLAGS})
set(PERI_SHALE_KERNEL_FLAGS_avx512 ${PERI_SHALE_ROW_FLAGS})
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND
   CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  list(APPEND PERI_SHALE_KERNEL_FLAGS_avx2 -mavx2)
  list(APPEND PERI_SHALE_KERNEL_FLAGS_avx512 -mavx512f)
endif()
# (per directory: called for the directory of each target that compiles them)
macro(peri_shale_kernel_flags)
  set_source_files_properties(${PERI_SHALE_DIR}/peri_shale_bond_rows.cpp
    ${PERI_SHALE_DIR}/peri_shale_bond_blocks.cpp ${PERI_SHALE_DIR}/peri_shale_state_rows.cpp
    ${ARGN}
    PROPERTIES COMPILE_OPTIONS "${PERI_SHALE_KERNEL_FLAGS_default}")
  set_source_files_properties(${PERI_SHALE_DIR}/peri_shale_bond_blocks_avx2.cpp ${ARGN}
    PROPERTIES COMPILE_OPTIONS "${PERI_SHALE_KERNEL_FLAGS_avx2}")
  set_source_files_properties(${PERI_SHALE_DIR}/peri_shale_bond_blocks_avx512.cpp ${ARGN}
    PROPERTIES COMPILE_OPTIONS "${PERI_SHALE_KERNEL_FLAGS_avx512}")
endmacro()
peri_shale_kernel_flags(TARGET_DIRECTORY lammps)
peri_shale_kernel_flags()

target_sources(lammps PRIVATE ${PERI_SHALE_SOURCES} ${PERI_SHALE_OMP_SOURCES})
target_include_directories(lammps PRIVATE ${PERI_SHALE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(lammps PRIVATE Eigen3::Eigen)

# Re-run LAMMPS's own style registration with our directory added, so that
# the generated style headers (and `lmp -h`) know the package; the LAMMPS
# tree itself is never edited.
RegisterStyles(${PERI_SHALE_DIR})
RegisterPackages(${PERI_SHALE_DIR})
GenerateStyleHeaders(${LAMMPS_STYLES_DIR})
GeneratePackagesHeaders(${LAMMPS_STYLES_DIR})
file(READ ${LAMMPS_STYLES_DIR}/lmpinstalledpkgs.h _pkgs)
if(NOT _pkgs MATCHES "PERI_SHALE")
  string(REPLACE "  \"PLUGIN\",\n" "  \"PERI_SHALE\",\n  \"PLUGIN\",\n" _pkgs "${_pkgs}")
  file(WRITE ${LAMMPS_STYLES_DIR}/lmpinstalledpkgs.h.tmp "${_pkgs}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different
    ${LAMMPS_STYLES_DIR}/lmpinstalledpkgs.h.tmp ${LAMMPS_STYLES_DIR}/lmpinstalledpkgs.h)
endif()

# ---------------------------------------------------------------------------
# The package as a plugin: same sources, compiled against the LAMMPS tree
# ---------------------------------------------------------------------------
if(PERI_SHALE_PLUGIN)
  add_library(peri_shaleplugin MODULE ${PERI_SHALE_SOURCES} ${PERI_SHALE_DIR}/peri_shale_plugin.cpp)
  target_include_directories(peri_shaleplugin PRIVATE ${PERI_SHALE_DIR}
    ${LAMMPS_SOURCE_DIR}/src ${LAMMPS_SOURCE_DIR}/src/PLUGIN)
  target_compile_definitions(peri_shaleplugin PRIVATE
    $<TARGET_PROPERTY:lammps,INTERFACE_COMPILE_DEFINITIONS>)
  target_link_libraries(peri_shaleplugin PRIVATE MPI::MPI_CXX Eigen3::Eigen)
  set_target_properties(peri_shaleplugin PROPERTIES PREFIX "" SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

if(PERI_SHALE_PLAIN_LAMMPS AND PERI_SHALE_TESTS)
  include(ExternalProject)
  ExternalProject_Add(lammps_plain
    SOURCE_DIR ${LAMMPS_SOURCE_DIR}/cmake
    BINARY_DIR ${CMAKE_BINARY_DIR}/lammps_plain
    CMAKE_ARGS -C ${LAMMPS_SOURCE_DIR}/cmake/presets/all_off.cmake
      -DPKG_PERI=ON -DPKG_PLUGIN=ON -DBUILD_MPI=ON -DBUILD_OMP=OFF
      -DWITH_PNG=OFF -DWITH_JPEG=OFF -DWITH_GZIP=OFF -DWITH_FFMPEG=OFF
      -DBUILD_TOOLS=OFF -DDOWNLOAD_POTENTIALS=OFF -DLAMMPS_MACHINE=plain
      -DBUILD_SHARED_LIBS=ON -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE_PROGRAM}
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${CMAKE_BINARY_DIR}/lammps_plain/lmp_plain
      ${CMAKE_BINARY_DIR}/lammps_plain/liblammps_plain.so)
  set(LMP_PLAIN ${CMAKE_BINARY_DIR}/lammps_plain/lmp_plain)
  # LAMMPS's Python module over this shared LAMMPS (which loads the package
  # as a plugin): build/python/lammps, the module of the LAMMPS source in
  # use with liblammps_plain.so beside it, so PYTHONPATH=build/python is all
  # a script needs (examples/S3_two_ply/sweep.py)
  add_custom_target(peri_shale_python ALL
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${LAMMPS_SOURCE_DIR}/python/lammps
      ${CMAKE_BINARY_DIR}/python/lammps
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_BINARY_DIR}/lammps_plain/liblammps_plain.so
      ${CMAKE_BINARY_DIR}/python/lammps/
    DEPENDS lammps_plain
    COMMENT "PERI_SHALE: LAMMPS's Python module in build/python")
endif()

if(PERI_SHALE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
