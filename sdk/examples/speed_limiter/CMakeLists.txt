# An out-of-tree catsim plugin: builds against the installed SDK only.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<catsim prefix> && cmake --build build
#   CATSIM_PLUGIN_PATH=$PWD/build/plugins catsim-host scenario.yaml
cmake_minimum_required(VERSION 3.22)
project(speed_limiter LANGUAGES CXX)
find_package(catsim 0.1 REQUIRED)
catsim_add_plugin(NAME speed_limiter SOURCES src/speed_limiter.cpp)
