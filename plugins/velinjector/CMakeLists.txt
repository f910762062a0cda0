# the CSV is read by the SDK's strict reader (catsim/csv.hpp): every error at its line and column
catsim_add_plugin(NAME velinjector SOURCES src/velinjector.cpp src/csv_profile.cpp)
