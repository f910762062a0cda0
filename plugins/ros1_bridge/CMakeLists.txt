# ROS 1 from Debian (libroscpp-dev, libtopic-tools-dev): skipped, with a note, where absent
find_package(PkgConfig REQUIRED)
pkg_check_modules(ROSCPP IMPORTED_TARGET roscpp topic_tools)
if(NOT ROSCPP_FOUND)
  message(STATUS "ros1_bridge: roscpp not found (apt-get install libroscpp-dev libtopic-tools-dev): not built")
  return()
endif()
catsim_add_plugin(NAME ros1_bridge SOURCES src/ros1_bridge.cpp LINK PkgConfig::ROSCPP)
