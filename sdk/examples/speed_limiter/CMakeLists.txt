# An out-of-tree catsim plugin: builds against the installed SDK only.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<catsim prefix> && cmake --build build
#   ctest --test-dir build                                   # the fixture test
#   cmake --install build --prefix <catsim prefix>           # the installed catsim-host now finds it
cmake_minimum_required(VERSION 3.22)
project(speed_limiter LANGUAGES CXX)
find_package(catsim 0.1 REQUIRED)
catsim_add_plugin(NAME speed_limiter SOURCES src/speed_limiter.cpp)

enable_testing()
add_executable(test_speed_limiter test/test_speed_limiter.cpp)
target_link_libraries(test_speed_limiter PRIVATE catsim::testing)
add_dependencies(test_speed_limiter catsim_speed_limiter)
add_test(NAME speed_limiter COMMAND test_speed_limiter)
# the plugin under test from this build; everything else from the installed catsim
set_tests_properties(speed_limiter PROPERTIES ENVIRONMENT "CATSIM_PLUGIN_PATH=${CMAKE_BINARY_DIR}/plugins")
