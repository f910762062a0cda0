catsim_add_plugin(NAME lidar3d SOURCES src/lidar3d.cpp LINK catsim::scene)
