pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
# the figure code shared by catsim-plot and the plotter plugin
add_library(catsim_plotlib STATIC plotlib/plot.cpp)
target_include_directories(catsim_plotlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/plotlib)
target_link_libraries(catsim_plotlib PUBLIC PkgConfig::CAIRO PRIVATE PkgConfig::FONTCONFIG)
set_target_properties(catsim_plotlib PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(catsim-plot catsim_plot.cpp)
target_link_libraries(catsim-plot PRIVATE catsim_plotlib catsim_bagio catsim_core)
install(TARGETS catsim-plot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
