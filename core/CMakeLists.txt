# the microkernel: knows no plugin by name. Its headers are private: the host and
# the test fixture use them here, tools reach the kernel only through client/.
add_library(catsim_core SHARED
  config/yaml_doc.cpp
  config/manifest.cpp
  config/plugin_index.cpp
  config/scenario.cpp
  config/resolve.cpp
  config/expand.cpp
  config/wire.cpp
  config/eval.cpp
  config/msg_yaml.cpp
  bus/bus.cpp
  bus/channels.cpp
  bus/budget.cpp
  bus/protocol.cpp
  bus/watch.cpp
  plugin/loader.cpp
  sched/scheduler.cpp
  sched/workers.cpp
  host/host.cpp
  host/host_api.cpp
  host/world_control.cpp
  host/broker_gateway.cpp
  host/graph_publisher.cpp
  host/report.cpp
  host/isolate.cpp
  client/client.cpp
  client/process.cpp
  embed/host.cpp)
target_include_directories(catsim_core
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/client/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/embed/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(catsim_core
  PUBLIC catsim::sdk
  PRIVATE yaml-cpp iceoryx_posh::iceoryx_posh iceoryx_posh::iceoryx_posh_roudi iceoryx_hoofs::iceoryx_hoofs
          Boost::filesystem PkgConfig::MUPARSERX ${CMAKE_DL_LIBS})
set_target_properties(catsim_core PROPERTIES EXPORT_NAME core)
install(TARGETS catsim_core EXPORT catsimTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# what tools link: the client face of the kernel (installed: external controllers, third-party tools)
add_library(catsim_client INTERFACE)
target_link_libraries(catsim_client INTERFACE catsim_core)
set_target_properties(catsim_client PROPERTIES EXPORT_NAME client)
add_library(catsim::client ALIAS catsim_client)
install(TARGETS catsim_client EXPORT catsimTargets)
install(FILES client/include/catsim/client/client.hpp client/include/catsim/client/process.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/catsim/client)

# the embedding face: a host inside the caller's program (catsim/host.hpp); catsim-host's
# main, the plugin fixture and the Python module stand on it
add_library(catsim_host INTERFACE)
target_link_libraries(catsim_host INTERFACE catsim_core)
set_target_properties(catsim_host PROPERTIES EXPORT_NAME host)
add_library(catsim::host ALIAS catsim_host)
install(TARGETS catsim_host EXPORT catsimTargets)
install(FILES embed/include/catsim/host.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/catsim)

# the kernel's insides, for its own tests and benchmarks only
add_library(catsim_core_internal INTERFACE)
target_include_directories(catsim_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(catsim_core_internal INTERFACE catsim_core yaml-cpp)

add_executable(catsim-host host/main.cpp)
target_link_libraries(catsim-host PRIVATE catsim_host)
target_compile_definitions(catsim-host PRIVATE CATSIM_VERSION="${PROJECT_VERSION}")
# mimalloc as the host's allocator (measured in the same runs: a one-tick 1000-car command
# 0.41 -> 0.32 s, its run loop 8-10 % faster than glibc's; jemalloc and tcmalloc in between):
# linked first, kept though no symbol is named, it serves every library and plugin of the
# process. Not under the sanitizers (they bring their own), never in a library (a process
# that loads one, Python, has allocated with its own allocator already)
find_package(mimalloc CONFIG)
if(mimalloc_FOUND AND NOT CATSIM_SANITIZE)
  target_link_libraries(catsim-host PRIVATE "-Wl,--push-state,--no-as-needed" mimalloc "-Wl,--pop-state")
  target_compile_definitions(catsim-host PRIVATE CATSIM_HOST_MIMALLOC=1)
  set(CATSIM_HOST_MIMALLOC 1 CACHE INTERNAL "catsim-host is linked with mimalloc")
else()
  set(CATSIM_HOST_MIMALLOC 0 CACHE INTERNAL "catsim-host is linked with mimalloc")
endif()
if(NOT mimalloc_FOUND AND NOT CATSIM_SANITIZE)
  message(WARNING "mimalloc not found (apt-get install libmimalloc-dev): catsim-host uses the C library's allocator")
endif()
install(TARGETS catsim-host RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# the plugin authors' test fixture (catsim/testing/plugin_fixture.hpp)
add_library(catsim_testing SHARED testing/plugin_fixture.cpp)
target_link_libraries(catsim_testing PUBLIC catsim::sdk PRIVATE catsim_core_internal)
set_target_properties(catsim_testing PROPERTIES EXPORT_NAME testing)
add_library(catsim::testing ALIAS catsim_testing)
install(TARGETS catsim_testing EXPORT catsimTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
