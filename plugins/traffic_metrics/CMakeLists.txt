find_package(nlohmann_json 3 REQUIRED)
catsim_add_plugin(NAME traffic_metrics SOURCES src/traffic_metrics.cpp LINK catsim::road catsim::plot nlohmann_json::nlohmann_json)
