# ROS 2 on the wire through catsim::ros2 (Cyclone DDS from Debian: cyclonedds-dev)
catsim_add_plugin(NAME ros2_bridge SOURCES src/ros2_bridge.cpp LINK catsim::ros2)
