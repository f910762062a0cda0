# the SDK: header-only plugin API (catsim::sdk) and the libraries beside it
# that plugins, tools and third parties share (catsim::bag, catsim::plot)
add_library(catsim_sdk INTERFACE)
add_library(catsim::sdk ALIAS catsim_sdk)
target_include_directories(catsim_sdk INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(catsim_sdk INTERFACE cxx_std_20)
set_target_properties(catsim_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS catsim_sdk EXPORT catsimTargets)
install(DIRECTORY include/catsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES MANIFEST.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

add_subdirectory(bag)
add_subdirectory(plot)
