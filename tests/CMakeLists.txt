# One GoogleTest executable per test file, so that a failing build of one file never hides the
# others; ctest runs every test case (gtest_discover_tests).
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(Boost 1.74 REQUIRED)

file(GLOB_RECURSE POLYCRACK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(test_source ${POLYCRACK_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  get_filename_component(test_dir ${test_source} DIRECTORY)
  get_filename_component(test_group ${test_dir} NAME)
  set(target ${test_group}_${test_name})
  add_executable(${target} ${test_source})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The tests' own code is compiled -O1 -g1 in every build type (the library keeps the build type's
  # flags): GoogleTest's assertion templates at -O3 -g cost about twice the compile time, and the
  # tests spend their time in the library. -g1 keeps the line tables for backtraces and the
  # sanitizers' reports. With -ffp-contract=off and no -ffast-math the optimisation level does
  # not change a floating-point result, so the bit-for-bit tests compare the same numbers.
  target_compile_options(${target} PRIVATE -O1 -g1)
  target_link_libraries(${target} PRIVATE polycrack GTest::gtest GTest::gtest_main Boost::headers
    CGAL::CGAL nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
  target_compile_definitions(${target} PRIVATE
    POLYCRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POLYCRACK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(test_group STREQUAL "install")
    # install/install_test.cpp installs this build tree and builds a project against it.
    target_compile_definitions(${target} PRIVATE
      POLYCRACK_CMAKE_COMMAND="${CMAKE_COMMAND}"
      POLYCRACK_CMAKE_GENERATOR="${CMAKE_GENERATOR}"
      POLYCRACK_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
      POLYCRACK_CXX_COMPILER_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER}"
      POLYCRACK_INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}"
      POLYCRACK_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
      POLYCRACK_INSTALL_INCLUDEDIR="${CMAKE_INSTALL_INCLUDEDIR}"
      POLYCRACK_INSTALL_DATADIR="${POLYCRACK_DATADIR}"
      POLYCRACK_INSTALL_DOCDIR="${CMAKE_INSTALL_DOCDIR}"
      POLYCRACK_WITH_PYTHON=$<BOOL:${POLYCRACK_WITH_PYTHON}>)
  endif()
  if(test_group STREQUAL "validation" OR test_name MATCHES "_slow_test$")
    # Whole compression tests (seconds to tens of seconds each; elsewhere a file named
    # *_slow_test.cpp, e.g. regression/calibrate_run_slow_test.cpp): labelled `slow` too, which the
    # sanitizer build of CI leaves out (ctest -LE slow). Plain TEST()s, so the tests are listed
    # from the source at configure time and the two labels set directly (gtest_discover_tests
    # would split the label list).
    gtest_add_tests(TARGET ${target} TEST_PREFIX "${test_group}." TEST_LIST discovered)
    set_tests_properties(${discovered} PROPERTIES LABELS "${test_group};slow")
  else()
    gtest_discover_tests(${target} TEST_PREFIX "${test_group}." DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS ${test_group})
  endif()
endforeach()

# `polycrack generate` of 3D specimens read back by VTK's XML readers (Debian's python3-vtk9;
# skipped, status 77, without it).
add_test(NAME specimen3d.GenerateVtkFiles COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/specimen3d/generate_vtk_test.py
  $<TARGET_FILE:polycrack_app> ${CMAKE_CURRENT_BINARY_DIR}/specimen3d_generate)
set_tests_properties(specimen3d.GenerateVtkFiles PROPERTIES LABELS specimen3d SKIP_RETURN_CODE 77 TIMEOUT 300)

# The Python module's tests (tests/python/, pytest through Debian's /usr/bin/python3; docs/python.md).
if(POLYCRACK_WITH_PYTHON)
  add_test(NAME python.module COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.module PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${POLYCRACK_PYTHON_BUILD_DIR};POLYCRACK_BIN=$<TARGET_FILE:polycrack_app>;POLYCRACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# Eigen 3 (Debian's libeigen3-dev, header-only) is an oracle only: of the principal axes and of the
# 3D time step's bound (the largest eigenvalue of the assembled stiffness).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(unit_principal_axes_test PRIVATE Eigen3::Eigen)
target_link_libraries(physics_time_step_bound3d_test PRIVATE Eigen3::Eigen)
