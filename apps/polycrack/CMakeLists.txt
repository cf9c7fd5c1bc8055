file(GLOB POLYCRACK_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(polycrack_app ${POLYCRACK_APP_SOURCES})
set_target_properties(polycrack_app PROPERTIES OUTPUT_NAME polycrack)
target_link_libraries(polycrack_app PRIVATE polycrack CLI11::CLI11 nlohmann_json::nlohmann_json)
if(POLYCRACK_MPI)
  target_link_libraries(polycrack_app PRIVATE MPI::MPI_CXX)
  # The C API only: no deprecated C++ bindings.
  target_compile_definitions(polycrack_app PRIVATE POLYCRACK_HAVE_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
