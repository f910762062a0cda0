# A program that runs a scenario inside itself with catsim::Host and drives a car through
# the run's own channels (a cruise controller in the caller's loop, no plugin, no second process).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<catsim prefix> && cmake --build build
#   build/embed_cruise [target m/s] [seconds]
cmake_minimum_required(VERSION 3.22)
project(embed_cruise LANGUAGES CXX)
if(NOT TARGET catsim::host)
  find_package(catsim 0.1 REQUIRED)
endif()
add_executable(embed_cruise src/embed_cruise.cpp)
target_compile_features(embed_cruise PRIVATE cxx_std_20)
target_link_libraries(embed_cruise PRIVATE catsim::host)
