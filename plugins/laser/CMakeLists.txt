catsim_add_plugin(NAME laser SOURCES src/laser.cpp LINK catsim::scene)
