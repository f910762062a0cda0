# catsim::world: /world/description (catsim_msgs/WorldDescription) as plain values, read and
# written in one place, with the CAT Vehicle's shape. Installed next to catsim::sdk.
catsim_sdk_library(NAME world SOURCES src/world.cpp PRIVATE_LINK yaml-cpp)
