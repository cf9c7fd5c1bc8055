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
  target_link_libraries(${target} PRIVATE polycrack GTest::gtest GTest::gtest_main Boost::headers
    CGAL::CGAL nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
  target_compile_definitions(${target} PRIVATE
    POLYCRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POLYCRACK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${target} TEST_PREFIX "${test_group}." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${test_group})
endforeach()
