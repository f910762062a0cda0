catsim_add_plugin(NAME stepvel SOURCES src/stepvel.cpp)
