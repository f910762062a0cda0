find_package(BZip2 REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
# the bag reader/writer shared by the recorder plugin and catsim-bag
add_library(catsim_bagio STATIC bagio/bag.cpp)
target_include_directories(catsim_bagio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bagio)
target_link_libraries(catsim_bagio PUBLIC catsim::sdk PRIVATE BZip2::BZip2 PkgConfig::LZ4)
set_target_properties(catsim_bagio PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(catsim-bag catsim_bag.cpp)
target_link_libraries(catsim-bag PRIVATE catsim_core catsim_bagio)
install(TARGETS catsim-bag RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
