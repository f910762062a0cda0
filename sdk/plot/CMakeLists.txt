# catsim::plot: time-series figures (cairo), shared by catsim-plot and the
# plotter plugin. Installed next to catsim::sdk.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)  # PNGs written at a faster zlib level than cairo's
catsim_sdk_library(NAME plot SOURCES src/plot.cpp PRIVATE_LINK PkgConfig::CAIRO PkgConfig::FONTCONFIG PkgConfig::PNG)
