# libFuzzer targets (docs/reliability.md), built only with -DPOLYCRACK_FUZZ=ON and clang:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DPOLYCRACK_FUZZ=ON \
#         -DPOLYCRACK_OPENMP=OFF -DPOLYCRACK_BUILD_TESTS=OFF -DPOLYCRACK_BUILD_BENCH=OFF
#   cmake --build build-fuzz --target fuzz_config fuzz_intersection
#   build-fuzz/fuzz/fuzz_config -max_total_time=60 -dict=fuzz/config.dict CORPUS_DIR examples
#   build-fuzz/fuzz/fuzz_intersection -max_total_time=60 CORPUS_DIR
# The targets compile the library sources they exercise, instrumented for coverage and with
# AddressSanitizer + UndefinedBehaviorSanitizer, instead of the whole library (cairo and the writers
# are not needed). A link error after a change means a source is missing here.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "POLYCRACK_FUZZ needs clang (libFuzzer): add -DCMAKE_CXX_COMPILER=clang++")
endif()

set(POLYCRACK_SRC ${PROJECT_SOURCE_DIR}/src/polycrack)
# The config fuzzer builds the test of every plane config it accepts and steps it, and generates the
# specimen of every 3D one: the layers from core to experiments and analysis, the 3D geometry and
# specimen, the config reader and the number format. Not the writers (reports, checkpoint), the run
# policy (run/) or the studies: nothing the set-up of a test reaches.
set(POLYCRACK_FUZZ_FOLDERS core geometry geometry3d model specimen specimen3d contact force integrate sim
  experiments analysis)
set(POLYCRACK_FUZZ_SOURCE_LIST)
foreach(folder ${POLYCRACK_FUZZ_FOLDERS})
  file(GLOB folder_sources CONFIGURE_DEPENDS ${POLYCRACK_SRC}/${folder}/*.cpp)
  list(APPEND POLYCRACK_FUZZ_SOURCE_LIST ${folder_sources})
endforeach()
list(APPEND POLYCRACK_FUZZ_SOURCE_LIST
  ${POLYCRACK_SRC}/config/config_reader.cpp
  ${POLYCRACK_SRC}/config/config_keys.cpp
  ${POLYCRACK_SRC}/config/config_text.cpp
  ${POLYCRACK_SRC}/config/nearest_name.cpp
  ${POLYCRACK_SRC}/formats/number_format.cpp)
# The outline partition is the one CGAL user; CGAL's -frounding-math stays on that file (as in the
# library's own build, src/polycrack/CMakeLists.txt).
set(POLYCRACK_FUZZ_CGAL_SOURCES ${POLYCRACK_SRC}/specimen/outline_partition.cpp)
list(REMOVE_ITEM POLYCRACK_FUZZ_SOURCE_LIST ${POLYCRACK_FUZZ_CGAL_SOURCES})
# clang's `undefined` has float-cast-overflow already (named here all the same, as in the top
# CMakeLists.txt); not float-divide-by-zero, which the polygon clip does on purpose.
set(POLYCRACK_FUZZ_SANITIZERS -fsanitize=address,undefined,float-cast-overflow
  -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer)
add_library(polycrack_fuzz_cgal OBJECT ${POLYCRACK_FUZZ_CGAL_SOURCES})
target_include_directories(polycrack_fuzz_cgal PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(polycrack_fuzz_cgal PUBLIC polycrack_options PRIVATE CGAL::CGAL)
target_compile_options(polycrack_fuzz_cgal PRIVATE ${POLYCRACK_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)
add_library(polycrack_fuzz_sources STATIC ${POLYCRACK_FUZZ_SOURCE_LIST} $<TARGET_OBJECTS:polycrack_fuzz_cgal>)
target_include_directories(polycrack_fuzz_sources PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(polycrack_fuzz_sources
  PUBLIC polycrack_options nlohmann_json::nlohmann_json $<LINK_ONLY:CGAL::CGAL>
  PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(polycrack_fuzz_sources PUBLIC ${POLYCRACK_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)
# voro++ (specimen3d/cells.cpp), uninstrumented: its header a system header, as in the library.
target_include_directories(polycrack_fuzz_sources SYSTEM PRIVATE ${VORO_INCLUDE_DIR})
target_link_libraries(polycrack_fuzz_sources PRIVATE ${VORO_LIBRARY})

foreach(name config intersection)
  add_executable(fuzz_${name} ${name}_fuzzer.cpp)
  target_link_libraries(fuzz_${name} PRIVATE polycrack_fuzz_sources)
  target_link_options(fuzz_${name} PRIVATE ${POLYCRACK_FUZZ_SANITIZERS} -fsanitize=fuzzer)
endforeach()

# The overlap of two convex polyhedra (geometry3d/): its own three sources, nothing else.
#   build-fuzz/fuzz/fuzz_polyhedron -max_total_time=60 CORPUS_DIR
add_executable(fuzz_polyhedron polyhedron_fuzzer.cpp
  ${POLYCRACK_SRC}/geometry3d/convex_polyhedron.cpp
  ${POLYCRACK_SRC}/geometry3d/polyhedron_clip.cpp
  ${POLYCRACK_SRC}/geometry3d/polyhedron_overlap.cpp)
target_include_directories(fuzz_polyhedron PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_polyhedron PRIVATE polycrack_options)
target_compile_options(fuzz_polyhedron PRIVATE ${POLYCRACK_FUZZ_SANITIZERS} -fsanitize=fuzzer)
target_link_options(fuzz_polyhedron PRIVATE ${POLYCRACK_FUZZ_SANITIZERS} -fsanitize=fuzzer)
