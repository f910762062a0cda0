catsim_add_plugin(NAME bag_recorder SOURCES src/bag_recorder.cpp LINK catsim::bag)
