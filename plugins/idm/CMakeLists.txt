catsim_add_plugin(NAME idm SOURCES src/idm.cpp)
