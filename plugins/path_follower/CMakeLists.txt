catsim_add_plugin(NAME path_follower SOURCES src/path_follower.cpp LINK catsim::road)
