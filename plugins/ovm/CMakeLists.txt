catsim_add_plugin(NAME ovm SOURCES src/ovm.cpp)
