# libcsv (Debian libcsv-dev): RFC 4180 parsing, strict mode
find_library(CSV_LIBRARY csv REQUIRED)
find_path(CSV_INCLUDE_DIR csv.h REQUIRED)
catsim_add_plugin(NAME velinjector SOURCES src/velinjector.cpp src/csv_profile.cpp LINK ${CSV_LIBRARY})
target_include_directories(catsim_velinjector PRIVATE ${CSV_INCLUDE_DIR})
