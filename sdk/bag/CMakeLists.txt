# catsim::bag: ROS 1 bags (writer, reader, reindex) plus the Recorder and
# Player the plugins and tools share. Installed next to catsim::sdk.
find_package(BZip2 REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
add_library(catsim_bag SHARED src/bag.cpp src/recorder.cpp)
add_library(catsim::bag ALIAS catsim_bag)
target_include_directories(catsim_bag PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(catsim_bag PUBLIC catsim::sdk PRIVATE BZip2::BZip2 PkgConfig::LZ4)
set_target_properties(catsim_bag PROPERTIES EXPORT_NAME bag)
install(TARGETS catsim_bag EXPORT catsimTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/catsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
