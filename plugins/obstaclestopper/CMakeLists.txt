catsim_add_plugin(NAME obstaclestopper SOURCES src/obstaclestopper.cpp)
