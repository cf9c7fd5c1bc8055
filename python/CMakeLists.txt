# The Python module `polycrack` (docs/python.md): pybind11 from Debian (python3-pybind11) for
# Debian's /usr/bin/python3 (the python3 on PATH may be another install). The module lands in
# BUILD/lib/python3/dist-packages/ and installs to PREFIX/lib/python3/dist-packages/ (on Debian's
# sys.path for PREFIX /usr/local), so that in both places the plotting scripts are at
# ../../../share/polycrack/ from it.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for (Debian's)")
find_package(pybind11 2.10 CONFIG REQUIRED)

set(POLYCRACK_PYTHONDIR lib/python3/dist-packages)
file(RELATIVE_PATH POLYCRACK_PYTHON_SCRIPTS_RELATIVE_DIR ${CMAKE_INSTALL_PREFIX}/${POLYCRACK_PYTHONDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/polycrack)
pybind11_add_module(polycrack_python polycrack_module.cpp)
set_target_properties(polycrack_python PROPERTIES OUTPUT_NAME polycrack
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${POLYCRACK_PYTHONDIR})
target_compile_definitions(polycrack_python PRIVATE
  POLYCRACK_PYTHON_SCRIPTS_RELATIVE_DIR="${POLYCRACK_PYTHON_SCRIPTS_RELATIVE_DIR}")
target_link_libraries(polycrack_python PRIVATE polycrack)
install(TARGETS polycrack_python LIBRARY DESTINATION ${POLYCRACK_PYTHONDIR})
set(POLYCRACK_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/${POLYCRACK_PYTHONDIR} PARENT_SCOPE)
