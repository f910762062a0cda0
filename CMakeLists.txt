cmake_minimum_required(VERSION 3.22)
project(catsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "build type" FORCE)
endif()

option(CATSIM_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CATSIM_BUILD_TESTS "build the tests and benchmarks" ON)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CATSIM_PLUGIN_BUILD_DIR ${PROJECT_BINARY_DIR}/plugins)
# where plugins install: the host searches <libdir>/catsim/plugins next to libcatsim_core
set(CATSIM_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/catsim/plugins)
# installed programs find libcatsim_core in <libdir>; libraries find each other in <libdir>;
# plugins find catsim::bag and catsim::plot three folders up (see CatsimPlugin.cmake)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# an installed program's RUNPATH: <bindir>/../<libdir>, and build/bin/../lib in the build tree
set(CATSIM_EXE_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
if(NOT CMAKE_INSTALL_LIBDIR STREQUAL "lib")
  list(APPEND CATSIM_EXE_RPATH "$ORIGIN/../lib")
endif()
# in-tree plugins (catsim_add_plugin) are built with their install RUNPATH too (see below)
set(CATSIM_IN_TREE_BUILD ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CATSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(iceoryx_hoofs CONFIG REQUIRED)
find_package(iceoryx_posh CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# double precision: no centimetre errors far from the origin, at about the same cost
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(MUPARSERX REQUIRED IMPORTED_TARGET muparserx)  # $(eval ...) in scenarios

include(cmake/CatsimPlugin.cmake)

add_subdirectory(sdk)
add_subdirectory(core)
add_subdirectory(tools)
add_subdirectory(plugins)
if(CATSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# What is installed is built with its install RUNPATH, made of $ORIGIN paths that hold in the
# build tree too: CMake's own build RUNPATH ends in empty entries (room for its install-time
# rewrite), and the loader reads an empty entry as the working directory, so a build-tree
# program would load a libc.so.6 or libyaml-cpp.so.0.7 lying where it is run.
foreach(lib catsim_core catsim_bag catsim_plot catsim_world catsim_road catsim_scene catsim_ros2 catsim_testing)
  if(TARGET ${lib})
    set_target_properties(${lib} PROPERTIES INSTALL_RPATH "$ORIGIN" BUILD_WITH_INSTALL_RPATH ON)
  endif()
endforeach()
foreach(exe catsim-host catsim-topic catsim-sweep catsim-bag catsim-plot catsim-view)
  if(TARGET ${exe})
    set_target_properties(${exe} PROPERTIES INSTALL_RPATH "${CATSIM_EXE_RPATH}" BUILD_WITH_INSTALL_RPATH ON)
  endif()
endforeach()

# the SDK package: find_package(catsim) -> catsim::sdk, catsim::bag, catsim::plot, catsim::world, catsim::road, catsim::scene,
# catsim::testing, catsim_add_plugin()
include(CMakePackageConfigHelpers)
install(EXPORT catsimTargets NAMESPACE catsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/catsim)
configure_package_config_file(cmake/catsimConfig.cmake.in ${PROJECT_BINARY_DIR}/catsimConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/catsim
                              PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/catsimConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/catsimConfig.cmake ${PROJECT_BINARY_DIR}/catsimConfigVersion.cmake
              cmake/CatsimPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/catsim)
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/catsim/configs)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/catsim/data)
