catsim_add_plugin(NAME bag_player SOURCES src/bag_player.cpp LINK catsim::bag catsim::world)
