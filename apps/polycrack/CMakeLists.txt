file(GLOB POLYCRACK_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(polycrack_app ${POLYCRACK_APP_SOURCES})
set_target_properties(polycrack_app PROPERTIES OUTPUT_NAME polycrack)
target_link_libraries(polycrack_app PRIVATE polycrack CLI11::CLI11 nlohmann_json::nlohmann_json)
