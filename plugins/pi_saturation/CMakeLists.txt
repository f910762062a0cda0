catsim_add_plugin(NAME pi_saturation SOURCES src/pi_saturation.cpp)
