add_library(catsim_sdk INTERFACE)
add_library(catsim::sdk ALIAS catsim_sdk)
target_include_directories(catsim_sdk INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(catsim_sdk INTERFACE cxx_std_20)
install(DIRECTORY include/catsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
