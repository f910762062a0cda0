# catsim::plot: time-series figures (cairo), shared by catsim-plot and the
# plotter plugin. Installed next to catsim::sdk.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
add_library(catsim_plot SHARED src/plot.cpp)
add_library(catsim::plot ALIAS catsim_plot)
target_include_directories(catsim_plot PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(catsim_plot PUBLIC catsim::sdk PRIVATE PkgConfig::CAIRO PkgConfig::FONTCONFIG)
set_target_properties(catsim_plot PROPERTIES EXPORT_NAME plot)
install(TARGETS catsim_plot EXPORT catsimTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/catsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
