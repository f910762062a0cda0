# A third-party program that reads catsim's (or rosbag's) bags with catsim::bag.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<catsim prefix> && cmake --build build
#   build/bag_summary run.bag
cmake_minimum_required(VERSION 3.22)
project(bag_summary LANGUAGES CXX)
find_package(catsim 0.1 REQUIRED)
add_executable(bag_summary src/bag_summary.cpp)
target_link_libraries(bag_summary PRIVATE catsim::bag)
