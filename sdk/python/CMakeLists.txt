# The Python package `catsim` (pybind11 + numpy from Debian): build/python/catsim after a build
# (PYTHONPATH=build/python /usr/bin/python3 -c 'import catsim'); `cmake --install` puts it in
# <libdir>/python3/dist-packages/catsim.
# Debian's interpreter, not one a version manager puts first on PATH
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed NumPy)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(CATSIM_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
set(CATSIM_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE INTERNAL "")
# the interpreter's library, for a host that is not a Python process (catsim-host running a
# Python controller): loaded by the plugin at run time, never linked
set(CATSIM_LIBPYTHON "libpython${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}.so.1.0" CACHE INTERNAL "")

# the bridge's table: shared by the extension and the `python` plugin
add_library(catsim_python_bridge INTERFACE)
add_library(catsim::python_bridge ALIAS catsim_python_bridge)
target_include_directories(catsim_python_bridge INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)

pybind11_add_module(catsim_python_ext MODULE src/module.cpp src/codec.cpp src/channels.cpp src/plugin_bridge.cpp)
target_link_libraries(catsim_python_ext PRIVATE catsim::host catsim_python_bridge)
# pybind11's own headers are not ours to warn about
target_include_directories(catsim_python_ext SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS} ${Python3_NumPy_INCLUDE_DIRS})
set_target_properties(catsim_python_ext PROPERTIES
  OUTPUT_NAME _catsim
  LIBRARY_OUTPUT_DIRECTORY ${CATSIM_PYTHON_BUILD_DIR}/catsim
  # <libdir>/python3/dist-packages/catsim -> <libdir>; build/python/catsim -> build/lib (built
  # with it: CMake's build RUNPATH ends in empty entries, the working directory to the loader)
  INSTALL_RPATH "$ORIGIN/../../..;$ORIGIN/../../lib"
  BUILD_WITH_INSTALL_RPATH ON)

set(py_files __init__.py msg.py gym.py _plugin.py)
foreach(f ${py_files})
  configure_file(catsim/${f} ${CATSIM_PYTHON_BUILD_DIR}/catsim/${f} COPYONLY)
endforeach()
list(TRANSFORM py_files PREPEND catsim/)
install(TARGETS catsim_python_ext LIBRARY DESTINATION ${CATSIM_PYTHON_INSTALL_DIR}/catsim)
install(FILES ${py_files} DESTINATION ${CATSIM_PYTHON_INSTALL_DIR}/catsim)
# the Python examples, where the installed scenarios look for them ($(dirname)/../sdk/examples/python)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/sdk/examples/python/ DESTINATION ${CMAKE_INSTALL_DATADIR}/catsim/sdk/examples/python
        FILES_MATCHING PATTERN "*.py")
