catsim_add_plugin(NAME external_sync SOURCES src/external_sync.cpp)
