catsim_add_plugin(NAME plotter SOURCES src/plotter.cpp LINK catsim::plot)
