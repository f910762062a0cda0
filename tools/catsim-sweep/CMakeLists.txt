find_package(nlohmann_json 3 REQUIRED)
add_executable(catsim-sweep main.cpp grid.cpp run.cpp slurm.cpp collect.cpp)
target_link_libraries(catsim-sweep PRIVATE catsim_client catsim::plot nlohmann_json::nlohmann_json yaml-cpp)
install(TARGETS catsim-sweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
