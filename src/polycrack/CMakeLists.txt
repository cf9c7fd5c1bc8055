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
target_include_directories(polycrack PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(polycrack PUBLIC cxx_std_20)
# voro++ is used by specimen3d/cells.cpp only; its header is a system header (no warnings of ours).
target_include_directories(polycrack SYSTEM PRIVATE ${VORO_INCLUDE_DIR} ${NLOPT_INCLUDE_DIR})
# polycrack_options (warnings, -Werror, -ffp-contract=off, sanitizers) is for this project's own
# targets only; an installed library does not impose them on its users (polycrackConfig.cmake.in).
target_link_libraries(polycrack
  PUBLIC $<BUILD_INTERFACE:polycrack_options>
  PRIVATE tomlplusplus::tomlplusplus PkgConfig::CAIRO $<LINK_ONLY:CGAL::CGAL> ${VORO_LIBRARY} ${NLOPT_LIBRARY}
  PUBLIC nlohmann_json::nlohmann_json)
if(POLYCRACK_SANITIZE)
  # The instrumented objects need the sanitizer runtimes wherever they are linked.
  target_link_options(polycrack INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()
# Where the plotting scripts are, relative to the program's directory (reports/plot_process.hpp).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/reports/plot_process.cpp PROPERTIES
  COMPILE_DEFINITIONS POLYCRACK_SCRIPTS_RELATIVE_DIR="${POLYCRACK_SCRIPTS_RELATIVE_DIR}")
if(POLYCRACK_OPENMP)
  target_link_libraries(polycrack PUBLIC OpenMP::OpenMP_CXX)
endif()
if(POLYCRACK_WITH_PYTHON)
  # The Python module links the library into a shared object: position-independent code, without
  # the interposition that -fPIC would otherwise assume of every function (so the hot path inlines
  # as in the program).
  set_target_properties(polycrack polycrack_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(polycrack PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
  target_compile_options(polycrack_cgal PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
endif()

install(TARGETS polycrack EXPORT polycrackTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/polycrack
  FILES_MATCHING PATTERN "*.hpp")
