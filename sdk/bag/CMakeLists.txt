# catsim::bag: ROS 1 bags (writer, reader, reindex) plus the Recorder and
# Player the plugins and tools share. Installed next to catsim::sdk.
find_package(BZip2 REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
catsim_sdk_library(NAME bag SOURCES src/bag.cpp src/recorder.cpp src/csv.cpp PRIVATE_LINK BZip2::BZip2 PkgConfig::LZ4)
