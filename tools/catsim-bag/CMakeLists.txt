add_executable(catsim-bag catsim_bag.cpp)
target_link_libraries(catsim-bag PRIVATE catsim_client catsim::bag)
install(TARGETS catsim-bag RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
