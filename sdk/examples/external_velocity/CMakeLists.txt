# The CAT Vehicle tutorial's velocity law as a program of its own, in lock step with a
# running catsim-host (the scenario's external_sync entry for its robot).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<catsim prefix> && cmake --build build
#   catsim-host scenario.yaml &  build/external_velocity ego
cmake_minimum_required(VERSION 3.22)
project(external_velocity LANGUAGES CXX)
if(NOT TARGET catsim::client)
  find_package(catsim 0.1 REQUIRED)
endif()
add_executable(external_velocity src/external_velocity.cpp)
target_compile_features(external_velocity PRIVATE cxx_std_20)
target_link_libraries(external_velocity PRIVATE catsim::client)
