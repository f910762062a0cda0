# catsim::scene: the world as sensors see it (Embree ray casting), one per process,
# fed from /world/description and /world/state. Installed next to catsim::sdk.
find_package(embree 3 REQUIRED)
catsim_sdk_library(NAME scene SOURCES src/scene.cpp PRIVATE_LINK embree)
target_link_libraries(catsim_scene PUBLIC catsim::world catsim::road)
