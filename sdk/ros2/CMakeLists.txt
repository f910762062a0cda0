# catsim::ros2: ROS 2's view of catsim's types (names, layout, REP-2011 type hashes, CDR) and a
# ROS 2 participant on Cyclone DDS, for the ROS 2 bridge and the tools. Installed next to catsim::sdk.
find_package(OpenSSL REQUIRED)     # SHA-256 of the type hashes
find_package(CycloneDDS REQUIRED)  # the participant: Eclipse Cyclone DDS, rmw_cyclonedds' middleware
catsim_sdk_library(NAME ros2 SOURCES src/types.cpp src/cdr.cpp src/dds.cpp PRIVATE_LINK OpenSSL::Crypto CycloneDDS::ddsc)
