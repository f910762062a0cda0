# catsim::ros2: ROS 2's view of catsim's types (names, layout, REP-2011 type hashes), for the
# ROS 2 bridge and the tools. Installed next to catsim::sdk.
find_package(OpenSSL REQUIRED)  # SHA-256 of the type hashes
catsim_sdk_library(NAME ros2 SOURCES src/types.cpp src/cdr.cpp PRIVATE_LINK OpenSSL::Crypto)
