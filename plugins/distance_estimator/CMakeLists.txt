catsim_add_plugin(NAME distance_estimator SOURCES src/distance_estimator.cpp)
