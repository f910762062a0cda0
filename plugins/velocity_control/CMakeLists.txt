catsim_add_plugin(NAME velocity_control SOURCES src/velocity_control.cpp)
