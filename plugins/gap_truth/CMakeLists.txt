catsim_add_plugin(NAME gap_truth SOURCES src/gap_truth.cpp LINK catsim::road)
