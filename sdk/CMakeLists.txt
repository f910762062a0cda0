# the SDK: header-only plugin API (catsim::sdk) and the libraries beside it
# that plugins, tools and third parties share (catsim::bag, catsim::plot, catsim::ros2, ...)
add_library(catsim_sdk INTERFACE)
add_library(catsim::sdk ALIAS catsim_sdk)
target_include_directories(catsim_sdk INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(catsim_sdk INTERFACE cxx_std_20)
set_target_properties(catsim_sdk PROPERTIES EXPORT_NAME sdk)
if(CATSIM_SANITIZE)
  # a sanitized catsim makes what builds against it link the sanitizers too (their runtime
  # must come first in a program's libraries)
  target_link_options(catsim_sdk INTERFACE -fsanitize=address,undefined)
endif()
install(TARGETS catsim_sdk EXPORT catsimTargets)
install(DIRECTORY include/catsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES MANIFEST.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# catsim_sdk_library(NAME <name> SOURCES ... [PRIVATE_LINK ...]): a shared library beside
# the SDK, exported as catsim::<name>, with its headers in <name>/include/catsim/<name>/
function(catsim_sdk_library)
  cmake_parse_arguments(L "" "NAME" "SOURCES;PRIVATE_LINK" ${ARGN})
  set(target catsim_${L_NAME})
  add_library(${target} SHARED ${L_SOURCES})
  add_library(catsim::${L_NAME} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC catsim::sdk PRIVATE ${L_PRIVATE_LINK})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${L_NAME})
  install(TARGETS ${target} EXPORT catsimTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/catsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

add_subdirectory(bag)
add_subdirectory(plot)
add_subdirectory(world)
add_subdirectory(road)
add_subdirectory(scene)
add_subdirectory(ros2)
add_subdirectory(python)
