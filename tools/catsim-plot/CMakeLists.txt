add_executable(catsim-plot catsim_plot.cpp)
target_link_libraries(catsim-plot PRIVATE catsim_client catsim::bag catsim::plot)
install(TARGETS catsim-plot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
