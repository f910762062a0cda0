# catsim::road: the ring road and the cars along it (layout, arc positions, leaders), from
# /world/description and /world/state, with no ray casting. Installed next to catsim::sdk.
catsim_sdk_library(NAME road SOURCES src/road.cpp)
target_link_libraries(catsim_road PUBLIC catsim::world)
