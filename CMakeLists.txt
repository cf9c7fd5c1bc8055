cmake_minimum_required(VERSION 3.25)
project(polycrack VERSION 0.1.0 LANGUAGES CXX)

# --- options (all prefixed) -------------------------------------------------------------------
option(POLYCRACK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(POLYCRACK_BUILD_BENCH "Build the Google Benchmark cases" ON)
option(POLYCRACK_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(POLYCRACK_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(POLYCRACK_OPENMP "Parallelise the time step with OpenMP" ON)
option(POLYCRACK_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
# The Python module (python/, docs/python.md); not in the sanitizer and fuzzing builds (an
# instrumented module cannot be loaded into an uninstrumented python).
option(POLYCRACK_PYTHON "Build the Python module polycrack (pybind11)" ON)
# Instruction set: the portable default runs on any x86-64 (SSE2); "native" compiles for the
# build machine (-march=native: AVX2/AVX-512 where present), for speed on that machine only.
set(POLYCRACK_ISA "portable" CACHE STRING "Instruction set: portable or native")
set_property(CACHE POLYCRACK_ISA PROPERTY STRINGS portable native)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# -O3 for the hot path; NDEBUG stays off in RelWithDebInfo so the cheap asserts remain active.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -g")
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# --- dependencies: Debian 12 packages only (scripts/install-deps) -----------------------------
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CGAL REQUIRED)
# voro++ (Debian voro++-dev: no CMake or pkg-config file): the Voronoi cells of the 3D specimen.
find_path(VORO_INCLUDE_DIR voro++.hh PATH_SUFFIXES voro++ REQUIRED)
find_library(VORO_LIBRARY voro++ REQUIRED)
# NLopt (Debian libnlopt-cxx-dev): the derivative-free optimiser of the calibration search
# (studies/calibration_search.cpp).
find_path(NLOPT_INCLUDE_DIR nlopt.hpp REQUIRED)
find_library(NLOPT_LIBRARY nlopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
if(POLYCRACK_OPENMP)
  find_package(OpenMP REQUIRED)
endif()
# MPI (OpenMPI from Debian) spreads `polycrack ensemble` over ranks; without it the ensemble runs
# in one process. Only the app links it (apps/polycrack/work_sharing.cpp).
find_package(MPI QUIET COMPONENTS CXX)
option(POLYCRACK_MPI "Spread polycrack ensemble over MPI ranks (default: ON when MPI is found)" ${MPI_CXX_FOUND})
if(POLYCRACK_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "POLYCRACK_MPI is ON but no MPI was found (scripts/install-deps installs libopenmpi-dev)")
endif()

# Compile options shared by every target of the project.
add_library(polycrack_options INTERFACE)
target_compile_options(polycrack_options INTERFACE
  -Wall -Wextra -pedantic
  # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  # Results must not change with FMA contraction (docs/style.md: deterministic on every build).
  -ffp-contract=off
  # sqrt as the instruction: with errno semantics GCC emits a library call on paths it deems cold
  # (measured in geometry/crossing_chain.cpp); errno is never read, and no result changes.
  -fno-math-errno)
if(POLYCRACK_WERROR)
  target_compile_options(polycrack_options INTERFACE -Werror)
endif()
# Debug builds (the sanitizer build of .ci/run among them) run the costly validations
# (core/assert.hpp: POLYCRACK_VALIDATE, kDebugValidation), e.g. the gather's written-slot check.
target_compile_definitions(polycrack_options INTERFACE $<$<CONFIG:Debug>:POLYCRACK_DEBUG_VALIDATE>)
if(NOT POLYCRACK_OPENMP)
  # Without OpenMP the `#pragma omp` lines are ignored on purpose (core/parallel.hpp); GCC has no
  # finer switch than -Wunknown-pragmas for them.
  target_compile_options(polycrack_options INTERFACE -Wno-unknown-pragmas)
endif()
if(POLYCRACK_ISA STREQUAL "native")
  target_compile_options(polycrack_options INTERFACE -march=native)
elseif(NOT POLYCRACK_ISA STREQUAL "portable")
  message(FATAL_ERROR "POLYCRACK_ISA must be portable or native, not '${POLYCRACK_ISA}'")
endif()
if(POLYCRACK_SANITIZE)
  # GCC's -fsanitize=undefined leaves out float-cast-overflow: a double cast to an integer type
  # that cannot hold it (NaN included) is undefined behaviour. Not float-divide-by-zero: the
  # polygon clip divides by zero on purpose (geometry/convex_intersection, branch-free).
  set(POLYCRACK_SANITIZERS -fsanitize=address,undefined,float-cast-overflow)
  target_compile_options(polycrack_options INTERFACE ${POLYCRACK_SANITIZERS} -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined,float-cast-overflow)
  target_link_options(polycrack_options INTERFACE ${POLYCRACK_SANITIZERS})
endif()

# --- install layout (GNUInstallDirs) -----------------------------------------------------------
#   bin/polycrack, share/polycrack/plot_*.py, share/doc/polycrack/{README.md,docs/,examples/},
#   include/polycrack/**.hpp, lib/libpolycrack.a, lib/cmake/polycrack/ (find_package config).
# The program finds its scripts relative to its own directory (reports/plot_process.hpp): the install's
# path from bin/ to share/polycrack/, compiled in as a relative path; the build tree gets a copy of
# the scripts at the same place relative to build/tests/ and one level above build/apps/polycrack/.
include(GNUInstallDirs)
set(POLYCRACK_DATADIR ${CMAKE_INSTALL_DATADIR}/polycrack)
file(RELATIVE_PATH POLYCRACK_SCRIPTS_RELATIVE_DIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/polycrack)
set(POLYCRACK_PLOT_SCRIPTS ${PROJECT_SOURCE_DIR}/scripts/plot_run.py ${PROJECT_SOURCE_DIR}/scripts/plot_ensemble.py
  ${PROJECT_SOURCE_DIR}/scripts/plot_calibration.py)
foreach(script ${POLYCRACK_PLOT_SCRIPTS})
  get_filename_component(script_name ${script} NAME)
  configure_file(${script} ${PROJECT_BINARY_DIR}/${POLYCRACK_DATADIR}/${script_name} COPYONLY)
endforeach()

set(POLYCRACK_WITH_PYTHON OFF)
if(POLYCRACK_PYTHON AND NOT POLYCRACK_SANITIZE AND NOT POLYCRACK_FUZZ)
  set(POLYCRACK_WITH_PYTHON ON)
endif()
add_subdirectory(src/polycrack)
add_subdirectory(apps/polycrack)
if(POLYCRACK_WITH_PYTHON)
  add_subdirectory(python)
endif()

install(PROGRAMS ${POLYCRACK_PLOT_SCRIPTS} DESTINATION ${POLYCRACK_DATADIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
# The CMake package: find_package(polycrack CONFIG REQUIRED), target polycrack::polycrack.
include(CMakePackageConfigHelpers)
set(POLYCRACK_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/polycrack)
install(EXPORT polycrackTargets NAMESPACE polycrack:: DESTINATION ${POLYCRACK_CMAKEDIR})
configure_package_config_file(cmake/polycrackConfig.cmake.in ${PROJECT_BINARY_DIR}/polycrackConfig.cmake
  INSTALL_DESTINATION ${POLYCRACK_CMAKEDIR} PATH_VARS POLYCRACK_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/polycrackConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/polycrackConfig.cmake ${PROJECT_BINARY_DIR}/polycrackConfigVersion.cmake
  DESTINATION ${POLYCRACK_CMAKEDIR})

if(POLYCRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POLYCRACK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(POLYCRACK_FUZZ)
  add_subdirectory(fuzz)
endif()
