# catsim::plot: time-series figures (cairo), shared by catsim-plot and the
# plotter plugin. Installed next to catsim::sdk.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
catsim_sdk_library(NAME plot SOURCES src/plot.cpp PRIVATE_LINK PkgConfig::CAIRO PkgConfig::FONTCONFIG)
