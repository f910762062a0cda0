# the microkernel: knows no plugin by name
add_library(catsim_core SHARED
  config/yaml_doc.cpp
  config/manifest.cpp
  config/scenario.cpp
  config/msg_yaml.cpp
  bus/bus.cpp
  bus/graph.cpp
  plugin/loader.cpp
  host/host.cpp)
target_include_directories(catsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(catsim_core
  PUBLIC catsim::sdk yaml-cpp
  PRIVATE iceoryx_posh::iceoryx_posh iceoryx_posh::iceoryx_posh_roudi iceoryx_hoofs::iceoryx_hoofs
          Boost::filesystem ${CMAKE_DL_LIBS})
set_target_properties(catsim_core PROPERTIES OUTPUT_NAME catsim_core)
install(TARGETS catsim_core LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_executable(catsim-host host/main.cpp)
target_link_libraries(catsim-host PRIVATE catsim_core)
install(TARGETS catsim-host RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# the plugin authors' test fixture (catsim/testing/plugin_fixture.hpp)
add_library(catsim_testing SHARED testing/plugin_fixture.cpp)
target_link_libraries(catsim_testing PUBLIC catsim::sdk PRIVATE catsim_core)
target_include_directories(catsim_testing PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(catsim::testing ALIAS catsim_testing)
install(TARGETS catsim_testing LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
