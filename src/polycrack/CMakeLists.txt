# The one library: every subsystem folder contributes its .cpp files.
file(GLOB_RECURSE POLYCRACK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(polycrack STATIC ${POLYCRACK_SOURCES})
target_include_directories(polycrack PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(polycrack
  PUBLIC polycrack_options
  PRIVATE tomlplusplus::tomlplusplus CGAL::CGAL PkgConfig::CAIRO
  PUBLIC nlohmann_json::nlohmann_json)
target_compile_definitions(polycrack PRIVATE POLYCRACK_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
if(POLYCRACK_OPENMP)
  target_link_libraries(polycrack PUBLIC OpenMP::OpenMP_CXX)
endif()
