# Locate (or fetch) the LAMMPS source tree and check that it is one we support.
#
# Sets LAMMPS_SOURCE_DIR (cache) and LAMMPS_VERSION_DATE (YYYYMMDD).

set(PERI_SHALE_MIN_LAMMPS 20250204)
set(PERI_SHALE_MIN_LAMMPS_TEXT "4 Feb 2025")

set(LAMMPS_SOURCE_DIR "" CACHE PATH
  "LAMMPS source tree to build against (empty: fetch Debian's lammps source package into a cache)")

if(NOT LAMMPS_SOURCE_DIR)
  message(STATUS "PERI_SHALE: fetching the LAMMPS source (tools/fetch-lammps.sh)")
  execute_process(
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/fetch-lammps.sh
    OUTPUT_VARIABLE _fetch_out
    RESULT_VARIABLE _fetch_rc)
  if(NOT _fetch_rc EQUAL 0)
    message(FATAL_ERROR "PERI_SHALE: fetching the LAMMPS source failed (exit ${_fetch_rc}). "
      "Pass -D LAMMPS_SOURCE_DIR=<lammps tree> to use a tree you already have.")
  endif()
  string(STRIP "${_fetch_out}" _fetch_out)
  string(REGEX REPLACE ".*\n" "" _fetch_out "${_fetch_out}")
  set(LAMMPS_SOURCE_DIR "${_fetch_out}" CACHE PATH
    "LAMMPS source tree to build against (empty: fetch Debian's lammps source package into a cache)" FORCE)
endif()

get_filename_component(LAMMPS_SOURCE_DIR "${LAMMPS_SOURCE_DIR}" ABSOLUTE)

# A LAMMPS tree has src/version.h, src/lammps.cpp, cmake/CMakeLists.txt and the PERI package.
foreach(_f src/version.h src/lammps.cpp cmake/CMakeLists.txt src/PERI/atom_vec_peri.cpp src/PLUGIN/plugin.cpp)
  if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/${_f}")
    message(FATAL_ERROR "PERI_SHALE: LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS "
      "source tree (no ${_f}). PERI_SHALE needs LAMMPS ${PERI_SHALE_MIN_LAMMPS_TEXT} or newer.")
  endif()
endforeach()

file(STRINGS "${LAMMPS_SOURCE_DIR}/src/version.h" _vline REGEX "define LAMMPS_VERSION ")
string(REGEX REPLACE ".*\"([0-9]+) ([A-Za-z]+) ([0-9]+)\".*" "\\1;\\2;\\3" _vparts "${_vline}")
list(LENGTH _vparts _vn)
if(NOT _vn EQUAL 3)
  message(FATAL_ERROR "PERI_SHALE: cannot read the LAMMPS version from ${LAMMPS_SOURCE_DIR}/src/version.h")
endif()
list(GET _vparts 0 _day)
list(GET _vparts 1 _mon)
list(GET _vparts 2 _year)
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months "${_mon}" _mi)
math(EXPR _mi "${_mi} + 1")
math(EXPR LAMMPS_VERSION_DATE "${_year} * 10000 + ${_mi} * 100 + ${_day}")
if(LAMMPS_VERSION_DATE LESS PERI_SHALE_MIN_LAMMPS)
  message(FATAL_ERROR "PERI_SHALE: LAMMPS in ${LAMMPS_SOURCE_DIR} is version "
    "${_day} ${_mon} ${_year}; PERI_SHALE needs LAMMPS ${PERI_SHALE_MIN_LAMMPS_TEXT} or newer.")
endif()
message(STATUS "PERI_SHALE: LAMMPS ${_day} ${_mon} ${_year} (${LAMMPS_VERSION_DATE}) in ${LAMMPS_SOURCE_DIR}")
