# PERI_SHALE test suite: unit tests of the pure physics, GoogleTest programs
# that drive LAMMPS through its C++ library interface, deck tests run by the
# built lmp (serial and under mpirun -np 2), and the plugin in a LAMMPS it was
# not compiled into.

# GoogleTest (libgtest-dev, libgmock-dev: `tools/install-deps.sh --tests`) is
# needed by the unit, library-interface, MPI and harness tests only: without
# it the deck, plugin, Python, valgrind and build tests still run (a machine
# set up for the demo configures as it is)
find_package(GTest QUIET)
if(NOT TARGET GTest::gtest OR NOT TARGET GTest::gtest_main)
  set(PERI_SHALE_GTEST OFF)
  message(STATUS "PERI_SHALE: GoogleTest not found: the unit, library-interface, MPI and "
                 "force-style harness tests are skipped (tools/install-deps.sh --tests installs it)")
else()
  set(PERI_SHALE_GTEST ON)
endif()

set(MPIEXEC_EXECUTABLE_FOR_TESTS ${MPIEXEC_EXECUTABLE})
set(MPI_EXTRA_FLAGS --oversubscribe)
execute_process(COMMAND id -u OUTPUT_VARIABLE _uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(_uid STREQUAL "0")
  list(APPEND MPI_EXTRA_FLAGS --allow-run-as-root)
endif()

set(PERI_SHALE_POTENTIALS ${PROJECT_SOURCE_DIR}/potentials)
set(TEST_ENV "LAMMPS_POTENTIALS=${PERI_SHALE_POTENTIALS};OMP_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1")

if(PERI_SHALE_GTEST)
# --- pure physics, no LAMMPS ---
peri_shale_kernel_flags()
add_executable(test_physics unit/test_physics.cpp unit/test_bond_model.cpp unit/test_bond_store.cpp unit/test_entry_constants.cpp unit/test_record.cpp unit/test_bond_rows.cpp unit/test_bond_blocks.cpp unit/test_bedding.cpp unit/test_geometry.cpp unit/test_cracks.cpp unit/test_strain.cpp unit/test_pair_input.cpp unit/test_pair_checks.cpp unit/test_pair_report.cpp unit/test_pair_record.cpp unit/test_family_record.cpp unit/test_fluid.cpp unit/test_softening.cpp unit/test_lattice_calibration.cpp unit/test_lps.cpp ${PERI_SHALE_PURE_SOURCES})
target_include_directories(test_physics PRIVATE ${PERI_SHALE_DIR} ${LAMMPS_SOURCE_DIR}/src)
# the pair style's texts are formatted with LAMMPS's copy of {fmt}, which
# liblammps compiles; here its header-only form
target_compile_definitions(test_physics PRIVATE FMT_HEADER_ONLY)
target_link_libraries(test_physics PRIVATE GTest::gtest_main Eigen3::Eigen)
add_test(NAME unit.physics COMMAND test_physics)
add_executable(test_numerics unit/test_numerics.cpp ${PERI_SHALE_DIR}/peri_shale_numerics.cpp)
target_include_directories(test_numerics PRIVATE ${PERI_SHALE_DIR})
target_link_libraries(test_numerics PRIVATE GTest::gtest_main Eigen3::Eigen)
add_test(NAME unit.numerics COMMAND test_numerics)

# --- LAMMPS through its library interface ---
add_library(peri_shale_testlib STATIC lammps_test_env.cpp)
target_link_libraries(peri_shale_testlib PUBLIC lammps GTest::gtest MPI::MPI_CXX)
target_include_directories(peri_shale_testlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PERI_SHALE_DIR})
target_compile_definitions(peri_shale_testlib PUBLIC
  PERI_SHALE_POTENTIALS="${PERI_SHALE_POTENTIALS}"
  PERI_SHALE_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")

foreach(t pair bad_input restart load_crack hard_cases commands bedding fluid softening heterogeneity adr lattice_calibration state_based)
  add_executable(test_${t} lammps/test_${t}.cpp lammps_test_main.cpp)
  target_link_libraries(test_${t} PRIVATE peri_shale_testlib)
  add_test(NAME lammps.${t} COMMAND test_${t})
  set_tests_properties(lammps.${t} PROPERTIES ENVIRONMENT "${TEST_ENV}")
endforeach()

# the OpenMP style against the serial one, on 2 threads
add_executable(test_omp lammps/test_omp.cpp lammps_test_main.cpp)
target_link_libraries(test_omp PRIVATE peri_shale_testlib)
add_test(NAME lammps.omp_2threads COMMAND test_omp)
set_tests_properties(lammps.omp_2threads PROPERTIES
  ENVIRONMENT "LAMMPS_POTENTIALS=${PERI_SHALE_POTENTIALS};OMP_NUM_THREADS=2" PROCESSORS 2)

# serial against 2 MPI ranks inside one program
add_executable(test_mpi lammps/test_mpi.cpp lammps_test_mpi_main.cpp)
target_link_libraries(test_mpi PRIVATE peri_shale_testlib)
add_test(NAME mpi.serial_vs_2ranks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPI_EXTRA_FLAGS} $<TARGET_FILE:test_mpi>)
set_tests_properties(mpi.serial_vs_2ranks PROPERTIES ENVIRONMENT "${TEST_ENV}" PROCESSORS 2)

# the same cracks however a run is split, restarted, rebalanced, sorted or
# renumbered, on 1, 2, 3 and 4 ranks (bitwise)
add_executable(test_reproducible lammps/test_reproducible.cpp lammps_test_mpi_main.cpp)
target_link_libraries(test_reproducible PRIVATE peri_shale_testlib)
add_test(NAME mpi.reproducible_1to4ranks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 4 ${MPI_EXTRA_FLAGS} $<TARGET_FILE:test_reproducible>)
set_tests_properties(mpi.reproducible_1to4ranks PROPERTIES ENVIRONMENT "${TEST_ENV}" PROCESSORS 2)
endif()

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

# steps that tally only the global energy and virial: the bond blocks tally
# them (no note, the blocks compute at thermo 1); with tally exact they take
# the exact loop and the log says so when most steps do (thermo 1), not
# otherwise (thermo 1000); the trajectory is the same bits in all three
add_test(NAME deck.blocks_tally_note
  COMMAND sh -c "B='${CMAKE_CURRENT_BINARY_DIR}/blocks_tally'; for c in 'exact 1' 'exact 1000' 'rows 1'; do set -- $c; '$<TARGET_FILE:lmp>' -in '${DECKS}/in.blocks_tally' -log none -var tally $1 -var thermo $2 -var pot '${PERI_SHALE_POTENTIALS}/shale.peri_shale' > \"$B\"_$1_$2.screen || exit 1; done; grep -h 'stand aside on steps\\|bond blocks (' \"$B\"_exact_1.screen \"$B\"_exact_1000.screen; echo CHECK notes at thermo 1000: $(grep -c 'stand aside on steps' \"$B\"_exact_1000.screen), tally rows: $(grep -c 'stand aside on steps' \"$B\"_rows_1.screen); a=$(grep 'CHECK blocks' \"$B\"_exact_1.screen); b=$(grep 'CHECK blocks' \"$B\"_exact_1000.screen); c=$(grep 'CHECK blocks' \"$B\"_rows_1.screen); [ -n \"$a\" ] && [ \"$a\" = \"$b\" ] && [ \"$a\" = \"$c\" ] && echo \"CHECK same trajectory: $a\"")
set_tests_properties(deck.blocks_tally_note PROPERTIES
  PASS_REGULAR_EXPRESSION "tally energy or virial: [0-9]+ of the first 100 steps.*bond blocks \\([a-z0-9]+\\) compute [1-9][0-9]* of 800 particles.*CHECK notes at thermo 1000: 0, tally rows: 0.*CHECK same trajectory: CHECK blocks tally: 19200 bonds"
  FAIL_REGULAR_EXPRESSION "ERROR")

# the blocks stand aside when a build would not fit in the memory a rank
# may take (PERI_SHALE_BLOCKS_MEMORY: GB per node, here 100 kB for the
# 2 ranks): the log says so on 2 of 2 ranks, the rows compute every
# particle, the trajectory the same bits as with the blocks on one rank
string(REPLACE ";" " " _mpi_flags "${MPI_EXTRA_FLAGS}")
add_test(NAME mpi.blocks_memory_rule
  COMMAND sh -c "B='${CMAKE_CURRENT_BINARY_DIR}/blocks_memory'; '$<TARGET_FILE:lmp>' -in '${DECKS}/in.blocks_tally' -log none -var thermo 1000 -var pot '${PERI_SHALE_POTENTIALS}/shale.peri_shale' > \"$B\"_free.screen || exit 1; PERI_SHALE_BLOCKS_MEMORY=0.0001 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${_mpi_flags} '$<TARGET_FILE:lmp>' -in '${DECKS}/in.blocks_tally' -log none -var thermo 1000 -var pot '${PERI_SHALE_POTENTIALS}/shale.peri_shale' > \"$B\"_tight.screen || exit 1; grep -h 'for memory\\|bond blocks (' \"$B\"_free.screen \"$B\"_tight.screen; a=$(grep 'CHECK blocks' \"$B\"_free.screen); b=$(grep 'CHECK blocks' \"$B\"_tight.screen); [ -n \"$a\" ] && [ \"$a\" = \"$b\" ] && echo \"CHECK same trajectory: $a\"")
set_tests_properties(mpi.blocks_memory_rule PROPERTIES
  PASS_REGULAR_EXPRESSION "compute 800 of 800 particles.*stand aside on 2 of 2 ranks for memory.*compute 0 of 800 particles.*CHECK same trajectory: CHECK blocks tally: 19200 bonds"
  FAIL_REGULAR_EXPRESSION "ERROR" PROCESSORS 2)

# the blocks' table of distinct columns within the memory rule
# (PERI_SHALE_BLOCKS_MEMORY 0.7 MB, serial): a homogeneous plate (few
# distinct columns) keeps its blocks, where the estimate of 20 bytes per
# entry before the shared columns refused them; a Weibull modulus (every
# bond its own stiffness) would need a column per entry: the blocks stand
# aside for memory, the trajectory the same bits as with the blocks. The
# bond lists' line: shared pairs for the plate, per entry for the Weibull
# body (its pairs pass an eighth of the entries; a version that printed the
# line at the build, before the stiffnesses, said shared for both)
add_test(NAME deck.blocks_memory_columns
  COMMAND sh -c "B='${CMAKE_CURRENT_BINARY_DIR}/blocks_columns'; for c in '0 0.0007' '6 0.0007' '6 100'; do set -- $c; PERI_SHALE_BLOCKS_MEMORY=$2 '$<TARGET_FILE:lmp>' -in '${DECKS}/in.blocks_tally' -log none -var thermo 1000 -var weibull $1 -var pot '${PERI_SHALE_POTENTIALS}/shale.peri_shale' > \"$B\"_$1_$2.screen || exit 1; done; grep -h 'for memory\\|bond blocks (\\|bond lists' \"$B\"_0_0.0007.screen \"$B\"_6_0.0007.screen \"$B\"_6_100.screen; a=$(grep 'CHECK blocks' \"$B\"_6_0.0007.screen); b=$(grep 'CHECK blocks' \"$B\"_6_100.screen); [ -n \"$a\" ] && [ \"$a\" = \"$b\" ] && echo \"CHECK same trajectory: $a\"")
set_tests_properties(deck.blocks_memory_columns PROPERTIES
  PASS_REGULAR_EXPRESSION "stiffnesses shared;.*compute 800 of 800 particles.*stiffnesses per entry;.*stand aside on 1 of 1 ranks for memory.*compute 0 of 800 particles.*stiffnesses per entry;.*compute 800 of 800 particles.*CHECK same trajectory: CHECK blocks tally: 19200 bonds, vx -0.0273763"
  FAIL_REGULAR_EXPRESSION "ERROR")

# the blocks kept across set-ups that change nothing they read (run 0, then
# runs) and built again after a new modulus between two runs: the same
# trajectory as without the blocks (a version that kept them through the
# new modulus gave vx -0.0580155 instead of -0.0799789)
add_test(NAME deck.blocks_kept
  COMMAND sh -c "B='${CMAKE_CURRENT_BINARY_DIR}/blocks_kept'; for b in yes no; do '$<TARGET_FILE:lmp>' -in '${DECKS}/in.blocks_kept' -log none -var blocks $b > \"$B\"_$b.screen || exit 1; done; a=$(grep 'CHECK blocks kept' \"$B\"_yes.screen); b=$(grep 'CHECK blocks kept' \"$B\"_no.screen); [ -n \"$a\" ] && [ \"$a\" = \"$b\" ] && echo \"CHECK same trajectory: $a\"")
set_tests_properties(deck.blocks_kept PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK same trajectory: CHECK blocks kept: vx -0.07997893"
  FAIL_REGULAR_EXPRESSION "ERROR")

# the lengths' and stiffnesses' layout changed between two runs (shared,
# full, either way): the same trajectory to the last bit, and the second
# run's memory says the layout did change (more with full)
add_test(NAME deck.constants_switch
  COMMAND sh -c "B='${CMAKE_CURRENT_BINARY_DIR}/constants_switch'; for p in 'shared shared' 'shared full' 'full shared' 'full full'; do set -- $p; '$<TARGET_FILE:lmp>' -in '${DECKS}/in.constants_switch' -log none -var c1 $1 -var c2 $2 > \"$B\"_$1_$2.screen || exit 1; done; n=$(grep -h '^CHECK constants' \"$B\"_*.screen | sed 's/.*: vx/vx/' | sort -u | wc -l); m1=$(grep 'Per MPI' \"$B\"_shared_shared.screen | tail -1 | awk '{print $(NF-1)}'); m2=$(grep 'Per MPI' \"$B\"_shared_full.screen | tail -1 | awk '{print $(NF-1)}'); awk -v a=$m1 -v b=$m2 'BEGIN {exit !(b > a)}' && echo \"CHECK second run: $m1 MB shared, $m2 MB full\"; [ \"$n\" = 1 ] && echo \"CHECK same trajectory in the 4 layouts: $(grep -h '^CHECK constants' \"$B\"_shared_full.screen | sed 's/.*: vx/vx/')\"")
set_tests_properties(deck.constants_switch PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK second run: [0-9.]+ MB shared, [0-9.]+ MB full.*CHECK same trajectory in the 4 layouts: vx -0.04265501057"
  FAIL_REGULAR_EXPRESSION "ERROR")

# a restart file of a body with a NULL type runs on, with the same bonds
add_test(NAME deck.restart_null_type
  COMMAND $<TARGET_FILE:lmp> -in ${DECKS}/in.restart_null_type -log none
    -var pot ${PERI_SHALE_POTENTIALS}/shale.peri_shale
    -var restart ${CMAKE_CURRENT_BINARY_DIR}/restart_null_type.restart)
set_tests_properties(deck.restart_null_type PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK bonds before: 1854.*CHECK bonds after: 1854"
  FAIL_REGULAR_EXPRESSION "ERROR")

# restart files: a straight run against one cut by write_restart and
# read_restart (the tagged records of this version), and files written by
# earlier versions (tests/data) continued on 1 and 2 ranks, bitwise the
# lines their straight run printed
add_test(NAME deck.restart_straight_vs_cut
  COMMAND sh -c "R='${CMAKE_CURRENT_BINARY_DIR}/restart_formats.restart'; a=$('$<TARGET_FILE:lmp>' -in '${DECKS}/in.restart_formats' -log none -var restart \"$R\" -var pot '${PERI_SHALE_POTENTIALS}/shale.peri_shale' | grep ^CHECK); b=$('$<TARGET_FILE:lmp>' -in '${DECKS}/in.restart_formats' -log none -var mode read -var restart \"$R\" -var pot '${PERI_SHALE_POTENTIALS}/shale.peri_shale' | grep ^CHECK); echo \"$a\"; echo \"$b\"; [ -n \"$a\" ] && [ \"$a\" = \"$b\" ] && echo 'CHECK cut run bitwise the straight one'")
set_tests_properties(deck.restart_straight_vs_cut PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK cut run bitwise the straight one" FAIL_REGULAR_EXPRESSION "ERROR")
# (LAMMPS reads the restart files of its own version: the stored files
# are per LAMMPS version, named by it, e.g. 4Feb2025)
file(STRINGS ${LAMMPS_SOURCE_DIR}/src/version.h _lammps_version_line REGEX "LAMMPS_VERSION")
string(REGEX REPLACE ".*\"([0-9]+) ([A-Za-z]+) ([0-9]+)\".*" "\\1\\2\\3" _lammps_version
  "${_lammps_version_line}")
foreach(f pair3_bonds5_load2 tagged_pair4)
  set(_file ${CMAKE_CURRENT_SOURCE_DIR}/data/restart_${f}.${_lammps_version}.restart)
  if(NOT EXISTS ${_file})
    message(STATUS "PERI_SHALE: no stored restart file restart_${f} of LAMMPS ${_lammps_version}: "
                   "test deck.restart_file_${f} skipped")
    continue()
  endif()
  add_test(NAME deck.restart_file_${f}
    COMMAND sh ${DECKS}/restart_file.sh ${_file} ${PERI_SHALE_POTENTIALS}/shale.peri_shale
      $<TARGET_FILE:lmp>)
  add_test(NAME deck.restart_file_${f}_mpi2
    COMMAND sh ${DECKS}/restart_file.sh ${_file} ${PERI_SHALE_POTENTIALS}/shale.peri_shale
      ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPI_EXTRA_FLAGS} $<TARGET_FILE:lmp>)
  set_tests_properties(deck.restart_file_${f} deck.restart_file_${f}_mpi2 PROPERTIES
    PASS_REGULAR_EXPRESSION "CHECK restart file continues bitwise" FAIL_REGULAR_EXPRESSION "ERROR")
  set_tests_properties(deck.restart_file_${f}_mpi2 PROPERTIES PROCESSORS 2)
endforeach()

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
  # the Python workflow: examples/S3_two_ply/sweep.py through LAMMPS's Python
  # module (build/python) and the plugin, short version (Debian's python3
  # with numpy and matplotlib)
  find_program(PERI_SHALE_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT PERI_SHALE_PYTHON)
    find_program(PERI_SHALE_PYTHON python3)
  endif()
  add_test(NAME python.s3_sweep_short
    COMMAND ${PERI_SHALE_PYTHON} ${PROJECT_SOURCE_DIR}/examples/S3_two_ply/sweep.py --short
      --out ${CMAKE_CURRENT_BINARY_DIR}/s3_sweep_short.png)
  set_tests_properties(python.s3_sweep_short PROPERTIES
    ENVIRONMENT "PERI_SHALE_BUILD=${CMAKE_BINARY_DIR};OMP_NUM_THREADS=1"
    PASS_REGULAR_EXPRESSION "CHECK sweep: 2 runs, ok"
    FAIL_REGULAR_EXPRESSION "FAIL;Traceback")
endif()

# --- the example decks, shortened (coarse grid, a few microseconds) ---
set(EXAMPLES ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME deck.s1_short
  COMMAND $<TARGET_FILE:lmp> -in in.s1 -log none -var dx 2e-3 -var tend 20e-6 -var images 0
    -var out ctest_s1
  WORKING_DIRECTORY ${EXAMPLES}/S1_notched_plate)
set_tests_properties(deck.s1_short PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK load force 850000.000000 N/m.*CHECK energy balance ok"
  FAIL_REGULAR_EXPRESSION "FAIL;ERROR")
# S1 (dx 1 mm, 30 us: bonds break from 12 us) with and without the bond
# blocks: the crack-tip logs the same bytes, the dissipated energy included
# (summed in the order the bonds break)
add_test(NAME deck.s1_blocks_same
  COMMAND sh -c "B='${CMAKE_CURRENT_BINARY_DIR}/s1_blocks'; for b in yes no; do '$<TARGET_FILE:lmp>' -in in.s1 -log none -var dx 1e-3 -var tend 30e-6 -var tipdt 2e-6 -var images 0 -var blocks $b -var out \"$B\"_$b > \"$B\"_$b.screen || exit 1; done; grep -h 'bond blocks (.*) compute [1-9]' \"$B\"_yes.screen \"$B\"_no.screen; cmp \"$B\"_yes_tips.dat \"$B\"_no_tips.dat && grep -c . \"$B\"_yes_tips.dat | sed 's/^/CHECK identical rows: /'"
  WORKING_DIRECTORY ${EXAMPLES}/S1_notched_plate)
set_tests_properties(deck.s1_blocks_same PROPERTIES
  PASS_REGULAR_EXPRESSION "bond blocks \\([a-z0-9]+\\) compute [1-9][0-9]* of 4000 particles.*CHECK identical rows: [1-9][0-9]"
  FAIL_REGULAR_EXPRESSION "differ;ERROR")
# bench/rows.sh compiles the rows and the blocks without LAMMPS (with the
# bond store and its shared pairs) and checks every force component of the
# blocks against the rows' bits: S3's 2d rows, the slab's 3d rows, each also
# small; the four checks in order, none differing
add_test(NAME bench.rows_micro COMMAND bash ${PROJECT_SOURCE_DIR}/bench/rows.sh 1)
set_tests_properties(bench.rows_micro PROPERTIES
  PASS_REGULAR_EXPRESSION "2d: [0-9]+ of 45000 particles[^\n]*differing from the rows': 0\\).*2d: [0-9]+ of 600 particles[^\n]*differing from the rows': 0\\).*3d: [0-9]+ of 17600 particles[^\n]*differing from the rows': 0\\).*3d: [0-9]+ of 600 particles[^\n]*differing from the rows': 0\\)"
  FAIL_REGULAR_EXPRESSION "differing from the rows': [1-9];error")
# S7's Weibull disc (7845 particles: the set-up's and re-neighboring's loops
# on the threads too, the per-entry factors among them; 8000 bonds broken by
# 150 us) on 2 OpenMP threads and serially: every position and velocity the
# same bits
add_test(NAME deck.s7_omp_same
  COMMAND sh -c "B='${CMAKE_CURRENT_BINARY_DIR}/s7_omp'; OMP_NUM_THREADS=1 '$<TARGET_FILE:lmp>' -in '${DECKS}/in.final_state' -var deck in.s7 -log none -screen none -var tend 150e-6 -var maps 0 -var out \"$B\"_serial || exit 1; OMP_NUM_THREADS=2 '$<TARGET_FILE:lmp>' -sf omp -pk omp 2 -in '${DECKS}/in.final_state' -var deck in.s7 -log none -screen none -var tend 150e-6 -var maps 0 -var out \"$B\"_omp || exit 1; grep -c . \"$B\"_serial.state; tail -1 \"$B\"_serial_load.dat | awk '{print \"CHECK broken bonds: \" $4}'; cmp \"$B\"_serial.state \"$B\"_omp.state && echo 'CHECK serial and threads: the same bits'"
  WORKING_DIRECTORY ${EXAMPLES}/S7_heterogeneous_disc)
set_tests_properties(deck.s7_omp_same PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK broken bonds: [1-9][0-9][0-9][0-9]+.*CHECK serial and threads: the same bits"
  FAIL_REGULAR_EXPRESSION "differ;ERROR")
# the 3d slab of S1 (9 layers, periodic in z): load 8.5 MPa x 100 mm x 18 mm
add_test(NAME deck.s1_slab_short
  COMMAND $<TARGET_FILE:lmp> -in in.s1_slab -log none -var dx 2e-3 -var tend 20e-6 -var images 0
    -var out ctest_s1_slab
  WORKING_DIRECTORY ${EXAMPLES}/S1_notched_plate)
set_tests_properties(deck.s1_slab_short PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK load force 15300.000000 N.*CHECK energy balance ok"
  FAIL_REGULAR_EXPRESSION "FAIL;ERROR")
add_test(NAME deck.s3_short
  COMMAND $<TARGET_FILE:lmp> -in in.s3 -log none -var dx 1.5e-3 -var tend 30e-6 -var images 0
    -var out short_np1
  WORKING_DIRECTORY ${EXAMPLES}/S3_two_ply)
add_test(NAME deck.s3_short_mpi2
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPI_EXTRA_FLAGS} $<TARGET_FILE:lmp>
    -in in.s3 -log none -var dx 1.5e-3 -var tend 30e-6 -var images 0 -var out short_np2
  WORKING_DIRECTORY ${EXAMPLES}/S3_two_ply)
set_tests_properties(deck.s3_short deck.s3_short_mpi2 PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK load force -825000.000000 N/m.*CHECK energy balance ok"
  FAIL_REGULAR_EXPRESSION "FAIL;ERROR")
set_tests_properties(deck.s3_short_mpi2 PROPERTIES PROCESSORS 2)
# scene S4 on a coarse grid (dx = 1 mm) at bedding angles 0 and 90 deg: both
# platens carry the same load, and the disc is weaker with the bedding
# along the load (s4_plots.py --check; no numpy needed)
find_program(PERI_SHALE_PY3 python3)
add_test(NAME deck.s4_short
  COMMAND sh -c "for th in 0 90; do '$<TARGET_FILE:lmp>' -in in.s4 -log none -var theta $th -var dx 1e-3 -var nsplit 2500 -var images 0 -var out ctest_s4_theta$th || exit 1; done; '${PERI_SHALE_PY3}' s4_plots.py --check ctest_s4"
  WORKING_DIRECTORY ${EXAMPLES}/S4_brazilian_disc)
set_tests_properties(deck.s4_short PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK S4 passed"
  FAIL_REGULAR_EXPRESSION "FAIL;ERROR;Traceback")
# the dump-to-VTK converter for ParaView (tools/peri_shale_vtk.py): positions,
# columns and time round trip, a malformed dump is an error naming the step
if(PERI_SHALE_PY3)
  add_test(NAME python.dump_to_vtk
    COMMAND ${PERI_SHALE_PY3} ${CMAKE_CURRENT_SOURCE_DIR}/python/check_vtk.py
      ${CMAKE_CURRENT_SOURCE_DIR}/../tools/peri_shale_vtk.py)
  set_tests_properties(python.dump_to_vtk PROPERTIES PASS_REGULAR_EXPRESSION "CHECK vtk passed")
  # and ParaView itself opens what it writes (when pvpython is installed:
  # Debian's python3-paraview; the set-up does not install it)
  find_program(PERI_SHALE_PVPYTHON pvpython)
  if(PERI_SHALE_PVPYTHON)
    add_test(NAME python.paraview_opens_vtk
      COMMAND ${PERI_SHALE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/check_paraview.py
        ${CMAKE_CURRENT_SOURCE_DIR}/../tools/peri_shale_vtk.py ${PERI_SHALE_PY3})
    set_tests_properties(python.paraview_opens_vtk PROPERTIES
      PASS_REGULAR_EXPRESSION "CHECK paraview passed" FAIL_REGULAR_EXPRESSION "Traceback")
  endif()
endif()
# the plotting tool (tools/peri_shale_plot.py, Debian's python3 with numpy and
# matplotlib) on small 2d and 3d dumps the test writes: figures, sheet, movie,
# slices; colour-bar range and axes against the data; bad input exits 2
find_program(PERI_SHALE_PY3_DEBIAN python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(PERI_SHALE_PY3_DEBIAN)
  add_test(NAME python.plot_tool
    COMMAND ${PERI_SHALE_PY3_DEBIAN} ${CMAKE_CURRENT_SOURCE_DIR}/python/check_plot.py
      ${CMAKE_CURRENT_SOURCE_DIR}/../tools/peri_shale_plot.py)
  set_tests_properties(python.plot_tool PROPERTIES PASS_REGULAR_EXPRESSION "CHECK plot passed"
    FAIL_REGULAR_EXPRESSION "Traceback" TIMEOUT 120)
endif()
# scene S6 at the He-Hutchinson check (s_v = s_h): a fracture driven by
# injection turns into a bedding plane of a tenth of the rock's fracture
# energy and crosses one as tough as the rock (about 2 x 60 s)
add_test(NAME deck.s6_turns_and_crosses
  COMMAND sh -c "'$<TARGET_FILE:lmp>' -in in.s6 -log none -var ratio 0.1 -var sv 2.0e6 -var out ctest_s6_r0.1 | grep 'ratio 0.1 .*: turned' && '$<TARGET_FILE:lmp>' -in in.s6 -log none -var ratio 1.0 -var sv 2.0e6 -var out ctest_s6_r1.0 | grep 'ratio 1.0 .*: crossed' && echo 'CHECK S6 passed'"
  WORKING_DIRECTORY ${EXAMPLES}/S6_hydraulic_fracture)
set_tests_properties(deck.s6_turns_and_crosses PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK S6 passed"
  FAIL_REGULAR_EXPRESSION "ERROR;Traceback")
# scene S5 on a coarse grid (dx = 1.5 mm, 40 us): a crack grows from the
# embedded flaw, and the energy balance holds (residual below 5 %, as in the
# scenes' self-checks)
add_test(NAME deck.s5_short
  COMMAND $<TARGET_FILE:lmp> -in in.s5 -log none -var dx 1.5e-3 -var tend 40e-6 -var images 0
    -var out ctest_s5
  WORKING_DIRECTORY ${EXAMPLES}/S5_3d_block)
set_tests_properties(deck.s5_short PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK S5: [1-9][0-9]* broken bonds, [1-9][0-9]* crack particles, energy residual 0\\.0[0-4]"
  FAIL_REGULAR_EXPRESSION "FAIL;ERROR")
# S5 checkpointed: restart files every 10 us, continued with in.s5_continue;
# the growth rows after the restart and the final state bitwise those of the
# straight run (outputs in the build folder)
add_test(NAME deck.s5_restart
  COMMAND sh ${DECKS}/s5_restart.sh $<TARGET_FILE:lmp> ${EXAMPLES}/S5_3d_block
    ${CMAKE_CURRENT_BINARY_DIR}/s5_restart)
set_tests_properties(deck.s5_restart PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK growth after the restart .* identical.*CHECK final positions and velocities bitwise the same"
  FAIL_REGULAR_EXPRESSION "FAIL;ERROR")
add_test(NAME deck.s2_short
  COMMAND $<TARGET_FILE:lmp> -in in.s2 -log none -var dx 2e-3 -var tend 30e-6 -var images 0
    -var out short
  WORKING_DIRECTORY ${EXAMPLES}/S2_sandstone)
set_tests_properties(deck.s2_short PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK load force -800000.000000 N/m.*CHECK energy balance ok"
  FAIL_REGULAR_EXPRESSION "FAIL;ERROR")

# the minimal 3d deck with an anisotropic block (pair_coeff 1 1 bedding 0 0 1
# ...): the energy balance with direction-dependent bonds breaking (kinetic
# + elastic + dissipated = work) within 1 % (0.19 % measured; 0.06 % without
# bedding)
add_test(NAME deck.minimal_3d_bedding
  COMMAND sh -c "'$<TARGET_FILE:lmp>' -in in.minimal_3d -var bedding 1 -log none && rm -f minimal_3d.*.dump"
  WORKING_DIRECTORY ${EXAMPLES}/minimal)
set_tests_properties(deck.minimal_3d_bedding PROPERTIES
  PASS_REGULAR_EXPRESSION "bedding normal \\(0 0 1\\).*CHECK minimal 3d: [1-9][0-9]* broken bonds, energy residual 0\\.00[0-9]"
  FAIL_REGULAR_EXPRESSION "FAIL;ERROR"
  RESOURCE_LOCK examples_minimal)    # (the same dump files as deck.minimal_3d)

# --- the minimal decks of the README: they run, their energy balance holds
# (residual below 5%, as in the scenes' self-checks), and their dumps carry
# the columns OVITO and ParaView read by name ---
foreach(d 2d 3d)
  add_test(NAME deck.minimal_${d}
    COMMAND sh -c "rm -f minimal_${d}.*.dump && '$<TARGET_FILE:lmp>' -in in.minimal_${d} -log none && sed -n '1,/ITEM: ATOMS/p' minimal_${d}.0.dump && last=$(ls minimal_${d}.*.dump | sort -t. -k2 -n | tail -1) && awk -v f=$last 'on && $6 > m { m = $6 } /ITEM: ATOMS/ { on = 1 } END { printf \"CHECK last dump %s: largest damage %.3f\\n\", f, m }' $last"
    WORKING_DIRECTORY ${EXAMPLES}/minimal)
endforeach()
# (each deck's last dump is the cracked body at the run's end)
set_tests_properties(deck.minimal_2d PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK minimal 2d: [1-9][0-9]* broken bonds, energy residual 0\\.0[0-4].*ITEM: ATOMS id type x y z damage ux uy uz sxx syy sxy mises.*CHECK last dump minimal_2d\\.[1-9][0-9]*\\.dump: largest damage (0\\.[0-9]*[1-9]|1\\.0)")
set_tests_properties(deck.minimal_2d PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR")
set_tests_properties(deck.minimal_3d PROPERTIES RESOURCE_LOCK examples_minimal)
set_tests_properties(deck.minimal_3d PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK minimal 3d: [1-9][0-9]* broken bonds, energy residual 0\\.0[0-4].*ITEM: ATOMS id type x y z damage ux uy uz szz mises.*CHECK last dump minimal_3d\\.[1-9][0-9]*\\.dump: largest damage (0\\.[0-9]*[1-9]|1\\.0)"
  FAIL_REGULAR_EXPRESSION "ERROR")

# --- valgrind memcheck on a small 2d run through every command ---
find_program(VALGRIND valgrind)
if(VALGRIND)
  add_test(NAME valgrind.memcheck_small_run
    COMMAND ${VALGRIND} --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite
      --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/valgrind/openmpi.supp
      $<TARGET_FILE:lmp> -in ${DECKS}/in.valgrind -log none
      -var pot ${PERI_SHALE_POTENTIALS}/shale.peri_shale
      -var restart ${CMAKE_CURRENT_BINARY_DIR}/valgrind.restart)
  set_tests_properties(valgrind.memcheck_small_run PROPERTIES
    PASS_REGULAR_EXPRESSION "ERROR SUMMARY: 0 errors")
else()
  message(STATUS "PERI_SHALE: valgrind not found: the memcheck test is skipped "
                 "(tools/install-deps.sh --tests installs it)")
endif()

# --- the build refuses a folder that is not LAMMPS, and a LAMMPS too old ---
set(FAKE_OLD ${CMAKE_CURRENT_BINARY_DIR}/fake_old_lammps)
foreach(f src/lammps.cpp cmake/CMakeLists.txt src/PERI/atom_vec_peri.cpp src/PLUGIN/plugin.cpp)
  file(WRITE ${FAKE_OLD}/${f} "")
endforeach()
file(WRITE ${FAKE_OLD}/src/version.h "#define LAMMPS_VERSION \"2 Aug 2023\"\n")
add_test(NAME cmake.refuses_a_folder_that_is_not_lammps
  COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/refuse1
    -DLAMMPS_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cmake.refuses_a_folder_that_is_not_lammps PROPERTIES
  PASS_REGULAR_EXPRESSION "is[ \n]+not[ \n]+a[ \n]+LAMMPS[ \n]+source[ \n]+tree")
add_test(NAME cmake.refuses_an_old_lammps
  COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/refuse2
    -DLAMMPS_SOURCE_DIR=${FAKE_OLD})
set_tests_properties(cmake.refuses_an_old_lammps PROPERTIES
  PASS_REGULAR_EXPRESSION "version[ \n]+2[ \n]+Aug[ \n]+2023")

# --- a machine set up for the demo only (no GoogleTest) configures the
# project: the tests that need it are skipped with a message (both README
# commands once failed on a fresh Debian 12 for want of GoogleMock) ---
add_test(NAME cmake.configures_without_googletest
  COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/no_gtest
    -DLAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON
    -DPERI_SHALE_PLAIN_LAMMPS=OFF -DPERI_SHALE_PLUGIN=OFF)
set_tests_properties(cmake.configures_without_googletest PROPERTIES
  PASS_REGULAR_EXPRESSION "GoogleTest not found.*force-style harness tests are skipped: no GoogleTest.*Build files have been written"
  FAIL_REGULAR_EXPRESSION "CMake Error")

# --- every source file follows the repository's (LAMMPS's) clang-format style ---
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format.clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/tools/format.sh --check)
  set_tests_properties(format.clang_format PROPERTIES
    ENVIRONMENT "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR}"
    PASS_REGULAR_EXPRESSION "all files follow")
else()
  message(STATUS "PERI_SHALE: clang-format not found: the format check is skipped "
                 "(tools/install-deps.sh --tests installs it)")
endif()

# --- LAMMPS's own force-style harness (unittest/force-styles of the LAMMPS
# source in use): test_pair_style with YAML files for peri/shale, built from
# LAMMPS's harness sources against this liblammps, Debian's googletest and
# libyaml; the reference values in the YAML files come from `test_pair_style
# -g` (see tests/force-styles/README) ---
set(HARNESS ${LAMMPS_SOURCE_DIR}/unittest/force-styles)
# the harness's shared sources: beside it up to LAMMPS 4 Feb 2025, one
# folder up (unittest/) in later versions (4 Jul 2026)
set(HARNESS_SHARED "")
foreach(_d ${HARNESS} ${LAMMPS_SOURCE_DIR}/unittest)
  if(NOT HARNESS_SHARED AND EXISTS ${_d}/yaml_writer.cpp AND EXISTS ${_d}/error_stats.cpp)
    set(HARNESS_SHARED ${_d})
  endif()
endforeach()
find_path(YAML_INCLUDE_DIR yaml.h)
find_library(YAML_LIBRARY yaml)
set(_harness_missing "")
if(NOT PERI_SHALE_GTEST)
  list(APPEND _harness_missing "GoogleTest")
elseif(TARGET GTest::gmock)
  set(PERI_SHALE_GMOCK GTest::gmock)
elseif(TARGET GTest::GMock)
  set(PERI_SHALE_GMOCK GTest::GMock)
else()
  list(APPEND _harness_missing "GoogleMock (libgmock-dev)")
endif()
if(NOT YAML_INCLUDE_DIR OR NOT YAML_LIBRARY)
  list(APPEND _harness_missing "libyaml (libyaml-dev)")
endif()
if(NOT EXISTS ${HARNESS}/test_pair_style.cpp OR NOT HARNESS_SHARED)
  list(APPEND _harness_missing "the harness sources in ${LAMMPS_SOURCE_DIR}/unittest")
endif()
if(NOT _harness_missing)
  set(FORCE_STYLE_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/force-styles)
  add_library(peri_shale_style_tests STATIC ${HARNESS_SHARED}/yaml_writer.cpp
    ${HARNESS_SHARED}/error_stats.cpp ${HARNESS}/test_config_reader.cpp ${HARNESS}/test_main.cpp)
  target_compile_definitions(peri_shale_style_tests PRIVATE TEST_INPUT_FOLDER=${FORCE_STYLE_TESTS})
  target_include_directories(peri_shale_style_tests PUBLIC ${HARNESS} ${HARNESS_SHARED}
    ${LAMMPS_SOURCE_DIR} ${YAML_INCLUDE_DIR})
  target_link_libraries(peri_shale_style_tests PUBLIC ${PERI_SHALE_GMOCK} lammps ${YAML_LIBRARY})
  add_executable(test_pair_style ${HARNESS}/test_pair_style.cpp)
  target_link_libraries(test_pair_style PRIVATE peri_shale_style_tests)
  add_executable(test_fix_timestep ${HARNESS}/test_fix_timestep.cpp)
  target_link_libraries(test_fix_timestep PRIVATE peri_shale_style_tests)
  file(GLOB FIX_YAML CONFIGURE_DEPENDS ${FORCE_STYLE_TESTS}/fix-timestep-*.yaml)
  foreach(y ${FIX_YAML})
    string(REGEX REPLACE "^.*fix-timestep-(.*)\\.yaml" "harness.fix_\\1" tname ${y})
    add_test(NAME ${tname} COMMAND test_fix_timestep ${y})
    set_tests_properties(${tname} PROPERTIES ENVIRONMENT "${TEST_ENV};OMP_PROC_BIND=false")
  endforeach()
  file(GLOB PAIR_YAML CONFIGURE_DEPENDS ${FORCE_STYLE_TESTS}/atomic-pair-*.yaml)
  foreach(y ${PAIR_YAML})
    string(REGEX REPLACE "^.*atomic-pair-(.*)\\.yaml" "harness.pair_\\1" tname ${y})
    add_test(NAME ${tname} COMMAND test_pair_style ${y})
    set_tests_properties(${tname} PROPERTIES ENVIRONMENT "${TEST_ENV};OMP_PROC_BIND=false")
  endforeach()
else()
  string(REPLACE ";" ", " _harness_missing "${_harness_missing}")
  message(STATUS "PERI_SHALE: LAMMPS's force-style harness tests are skipped: no "
                 "${_harness_missing} (tools/install-deps.sh --tests installs the packages)")
endif()
