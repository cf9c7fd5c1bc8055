# The one library: every subsystem folder contributes its .cpp files.
file(GLOB_RECURSE POLYCRACK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# CGAL is used by one file only, the once-per-specimen outline partition. Its target carries
# -frounding-math (for CGAL's interval filters), which also disables floating-point optimisations
# of every file it reaches; so that file is compiled apart and the rest of the library, the
# step's hot path above all, is compiled without it.
set(POLYCRACK_CGAL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/specimen/outline_partition.cpp)
list(REMOVE_ITEM POLYCRACK_SOURCES ${POLYCRACK_CGAL_SOURCES})
add_library(polycrack_cgal OBJECT ${POLYCRACK_CGAL_SOURCES})
target_include_directories(polycrack_cgal PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(polycrack_cgal PUBLIC polycrack_options PRIVATE CGAL::CGAL)
add_library(polycrack STATIC ${POLYCRACK_SOURCES} $<TARGET_OBJECTS:polycrack_cgal>)
target_include_directories(polycrack PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(polycrack
  PUBLIC polycrack_options
  PRIVATE tomlplusplus::tomlplusplus PkgConfig::CAIRO $<LINK_ONLY:CGAL::CGAL>
  PUBLIC nlohmann_json::nlohmann_json)
# Where the plotting scripts are, relative to the program's directory (io/plot_process.hpp).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/io/plot_process.cpp PROPERTIES
  COMPILE_DEFINITIONS POLYCRACK_SCRIPTS_RELATIVE_DIR="${POLYCRACK_SCRIPTS_RELATIVE_DIR}")
if(POLYCRACK_OPENMP)
  target_link_libraries(polycrack PUBLIC OpenMP::OpenMP_CXX)
endif()
