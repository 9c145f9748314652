# PERI_SHALE test suite: unit tests of the pure physics, GoogleTest programs
# that drive LAMMPS through its C++ library interface, deck tests run by the
# built lmp (serial and under mpirun -np 2), and the plugin in a LAMMPS it was
# not compiled into.

find_package(GTest REQUIRED)

set(MPIEXEC_EXECUTABLE_FOR_TESTS ${MPIEXEC_EXECUTABLE})
set(MPI_EXTRA_FLAGS --oversubscribe)
execute_process(COMMAND id -u OUTPUT_VARIABLE _uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(_uid STREQUAL "0")
  list(APPEND MPI_EXTRA_FLAGS --allow-run-as-root)
endif()

set(PERI_SHALE_POTENTIALS ${PROJECT_SOURCE_DIR}/potentials)
set(TEST_ENV "LAMMPS_POTENTIALS=${PERI_SHALE_POTENTIALS};OMP_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# --- pure physics, no LAMMPS ---
add_executable(test_physics unit/test_physics.cpp unit/test_geometry.cpp unit/test_cracks.cpp ${PERI_SHALE_PURE_SOURCES})
target_include_directories(test_physics PRIVATE ${PERI_SHALE_DIR})
target_link_libraries(test_physics PRIVATE GTest::gtest_main Eigen3::Eigen)
add_test(NAME unit.physics COMMAND test_physics)

# --- LAMMPS through its library interface ---
add_library(peri_shale_testlib STATIC lammps_test_env.cpp)
target_link_libraries(peri_shale_testlib PUBLIC lammps GTest::gtest MPI::MPI_CXX)
target_include_directories(peri_shale_testlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PERI_SHALE_DIR})
target_compile_definitions(peri_shale_testlib PUBLIC
  PERI_SHALE_POTENTIALS="${PERI_SHALE_POTENTIALS}"
  PERI_SHALE_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")

foreach(t pair bad_input restart load_crack)
  add_executable(test_${t} lammps/test_${t}.cpp lammps_test_main.cpp)
  target_link_libraries(test_${t} PRIVATE peri_shale_testlib)
  add_test(NAME lammps.${t} COMMAND test_${t})
  set_tests_properties(lammps.${t} PROPERTIES ENVIRONMENT "${TEST_ENV}")
endforeach()

# serial against 2 MPI ranks inside one program
add_executable(test_mpi lammps/test_mpi.cpp)
target_link_libraries(test_mpi PRIVATE peri_shale_testlib)
add_test(NAME mpi.serial_vs_2ranks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPI_EXTRA_FLAGS} $<TARGET_FILE:test_mpi>)
set_tests_properties(mpi.serial_vs_2ranks PROPERTIES ENVIRONMENT "${TEST_ENV}" PROCESSORS 2)

# --- decks run by lmp ---
set(DECKS ${CMAKE_CURRENT_SOURCE_DIR}/decks)
add_test(NAME deck.styles_listed COMMAND $<TARGET_FILE:lmp> -h)
set_tests_properties(deck.styles_listed PROPERTIES
  PASS_REGULAR_EXPRESSION "peri/shale.*peri/shale/bonds|peri/shale/bonds.*peri/shale")

add_test(NAME deck.bond_count_serial
  COMMAND $<TARGET_FILE:lmp> -in ${DECKS}/in.bond_count -log none -var pot ${PERI_SHALE_POTENTIALS}/shale.peri_shale)
add_test(NAME deck.bond_count_mpi2
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPI_EXTRA_FLAGS} $<TARGET_FILE:lmp>
    -in ${DECKS}/in.bond_count -log none -var pot ${PERI_SHALE_POTENTIALS}/shale.peri_shale)
set_tests_properties(deck.bond_count_serial deck.bond_count_mpi2 PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK bonds 4800 ok" FAIL_REGULAR_EXPRESSION "CHECK.*FAIL;ERROR")
set_tests_properties(deck.bond_count_mpi2 PROPERTIES PROCESSORS 2)

if(PERI_SHALE_PLUGIN AND TARGET lammps_plain)
  add_test(NAME plugin.load_in_plain_lammps
    COMMAND ${LMP_PLAIN} -in ${DECKS}/in.bond_count -log none
      -var pot ${PERI_SHALE_POTENTIALS}/shale.peri_shale
      -var plugin $<TARGET_FILE:peri_shaleplugin>)
  set_tests_properties(plugin.load_in_plain_lammps PROPERTIES
    PASS_REGULAR_EXPRESSION "CHECK bonds 4800 ok"
    FAIL_REGULAR_EXPRESSION "CHECK.*FAIL;ERROR")
  add_test(NAME plugin.plain_lammps_lacks_style
    COMMAND ${LMP_PLAIN} -in ${DECKS}/in.bond_count -log none
      -var pot ${PERI_SHALE_POTENTIALS}/shale.peri_shale)
  set_tests_properties(plugin.plain_lammps_lacks_style PROPERTIES
    PASS_REGULAR_EXPRESSION "Unrecognized pair style 'peri/shale'")
endif()
