# A C++ user's project against an installed polycrack (tests/install/install_test.cpp):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build && build/consumer
cmake_minimum_required(VERSION 3.25)
project(polycrack_consumer LANGUAGES CXX)
find_package(polycrack CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE polycrack::polycrack)
