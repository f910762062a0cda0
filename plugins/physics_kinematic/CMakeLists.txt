# the kinematic car: physics_bullet's physics core (its world files, drive and plugin glue)
catsim_add_plugin(NAME physics_kinematic SOURCES src/physics_kinematic.cpp LINK catsim_physics_core)
file(RELATIVE_PATH worlds_rel /p/${CATSIM_PLUGIN_INSTALL_DIR}/physics_kinematic /p/${CMAKE_INSTALL_DATADIR}/catsim/data/worlds)
file(RELATIVE_PATH prefix_rel /p/${CATSIM_PLUGIN_INSTALL_DIR}/physics_kinematic /p)  # the install prefix: /world/description names a world under it
target_compile_definitions(catsim_physics_kinematic PRIVATE CATSIM_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                                            CATSIM_WORLDS_FROM_PLUGIN="${worlds_rel}"
                                                            CATSIM_PREFIX_FROM_PLUGIN="${prefix_rel}")
