catsim_add_plugin(NAME python SOURCES src/python.cpp LINK catsim::python_bridge ${CMAKE_DL_LIBS})
target_compile_definitions(catsim_python PRIVATE CATSIM_LIBPYTHON="${CATSIM_LIBPYTHON}")
