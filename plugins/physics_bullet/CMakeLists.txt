# the physics core is a static library so the benchmark's bare loop drives the same cars, and
# physics_kinematic shares the world files, the drive and the plugin glue (vehicle_plugin.hpp);
# the Bullet car is a library of its own, so the kinematic car's plugin does not load Bullet
add_library(catsim_physics_core STATIC src/world_file.cpp src/kinematic.cpp)
target_include_directories(catsim_physics_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(catsim_physics_core PUBLIC catsim::sdk catsim::world PRIVATE yaml-cpp)
set_target_properties(catsim_physics_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(catsim_physics_bullet_sim STATIC src/sim.cpp)
target_link_libraries(catsim_physics_bullet_sim PUBLIC catsim_physics_core PkgConfig::BULLET)
set_target_properties(catsim_physics_bullet_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
catsim_add_plugin(NAME physics_bullet SOURCES src/physics_bullet.cpp LINK catsim_physics_bullet_sim)
# worlds: $CATSIM_DATA_PATH, the installed share/catsim/data/worlds (relative to the installed plugin), the source tree
file(RELATIVE_PATH worlds_rel /p/${CATSIM_PLUGIN_INSTALL_DIR}/physics_bullet /p/${CMAKE_INSTALL_DATADIR}/catsim/data/worlds)
file(RELATIVE_PATH prefix_rel /p/${CATSIM_PLUGIN_INSTALL_DIR}/physics_bullet /p)  # the install prefix: /world/description names a world under it
target_compile_definitions(catsim_physics_bullet PRIVATE CATSIM_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                                         CATSIM_WORLDS_FROM_PLUGIN="${worlds_rel}"
                                                         CATSIM_PREFIX_FROM_PLUGIN="${prefix_rel}")
