# benchmarks: print figures as ratios against a baseline measured in the same run
foreach(b bench_channel bench_startup bench_scheduler)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE catsim_core_internal iceoryx_posh::iceoryx_posh iceoryx_hoofs::iceoryx_hoofs)
  target_compile_definitions(${b} PRIVATE ${test_defs})
endforeach()
add_dependencies(bench_startup catsim-host catsim_stepvel)
add_dependencies(bench_scheduler catsim_noop)
# each runs briefly in the suite so it cannot rot; the figures come from running it by hand
add_test(NAME "bench: channel round trip runs" COMMAND bench_channel --quick)
add_test(NAME "bench: start to first tick runs" COMMAND bench_startup 1)
add_test(NAME "bench: scheduler cost runs" COMMAND bench_scheduler 2000)
set_tests_properties("bench: channel round trip runs" "bench: start to first tick runs" "bench: scheduler cost runs"
                     PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 300)

add_executable(bench_vehicles bench_vehicles.cpp)
target_link_libraries(bench_vehicles PRIVATE catsim_core_internal catsim_physics_bullet_sim)
target_compile_definitions(bench_vehicles PRIVATE ${test_defs})
add_dependencies(bench_vehicles catsim_physics_bullet)
add_test(NAME "bench: vehicles on the ring runs" COMMAND bench_vehicles --quick)
set_tests_properties("bench: vehicles on the ring runs" PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 600)

add_executable(bench_record bench_record.cpp)
target_link_libraries(bench_record PRIVATE catsim_core_internal catsim::bag)
target_compile_definitions(bench_record PRIVATE ${test_defs})
add_dependencies(bench_record catsim_physics_bullet catsim_bag_recorder)
add_test(NAME "bench: recording throughput runs" COMMAND bench_record --quick)
set_tests_properties("bench: recording throughput runs" PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 600)

add_executable(bench_sensors bench_sensors.cpp)
target_link_libraries(bench_sensors PRIVATE catsim_core_internal PkgConfig::BULLET)
target_compile_definitions(bench_sensors PRIVATE ${test_defs})
add_dependencies(bench_sensors catsim_physics_bullet catsim_laser catsim_distance_estimator catsim_lidar3d catsim_camera)
add_test(NAME "bench: sensors runs" COMMAND bench_sensors --quick)
set_tests_properties("bench: sensors runs" PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 600)

add_executable(bench_paper bench_paper.cpp)
target_link_libraries(bench_paper PRIVATE catsim_core_internal catsim_physics_bullet_sim)
target_compile_definitions(bench_paper PRIVATE ${test_defs})
add_dependencies(bench_paper catsim_physics_bullet catsim_velinjector catsim_velocity_control catsim_obstaclestopper
                 catsim_laser catsim_distance_estimator catsim_bag_recorder catsim_plotter catsim_idm catsim_gap_truth
                 catsim_path_follower catsim_traffic_metrics catsim-host)
add_test(NAME "bench: the paper's experiment and the ring road run" COMMAND bench_paper --quick)
set_tests_properties("bench: the paper's experiment and the ring road run" PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 600)

add_executable(bench_sweep bench_sweep.cpp)
target_compile_definitions(bench_sweep PRIVATE ${test_defs})
add_dependencies(bench_sweep catsim-host catsim-sweep catsim_physics_bullet catsim_stepvel catsim_laser)
add_test(NAME "bench: many runs and sweeps run" COMMAND bench_sweep --quick)
set_tests_properties("bench: many runs and sweeps run" PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 600
                     ENVIRONMENT "CATSIM_PLUGIN_PATH=${CATSIM_PLUGIN_BUILD_DIR}")

# the viewer's page in headless Chromium, and the host with and without it (a node script)
if(CATSIM_VIEW_PAGE_BUILT)
  file(GENERATE OUTPUT ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/bench_viewer CONTENT
"#!/bin/sh
# build/bin/bench_viewer [--quick]: fps of catsim-view's page, the host's rtf with and without it
export CATSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY} CATSIM_SOURCE=${PROJECT_SOURCE_DIR}
export CATSIM_VIEW_WEB=${PROJECT_SOURCE_DIR}/tools/catsim-view/web CATSIM_PLUGIN_PATH=\${CATSIM_PLUGIN_PATH:-${CATSIM_PLUGIN_BUILD_DIR}}
exec ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_viewer.mjs \"$@\"
" FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  add_test(NAME "bench: viewer fps and host rtf runs" COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/bench_viewer --quick)
  # it loads both cores on purpose: not beside the test that checks real time
  set_tests_properties("bench: viewer fps and host rtf runs" PROPERTIES TIMEOUT 300 RESOURCE_LOCK viewer-load)
endif()

# how soon a running host answers a tool's subscribe (no polling on the request path)
add_executable(bench_latency bench_latency.cpp)
target_link_libraries(bench_latency PRIVATE catsim_client)
target_compile_definitions(bench_latency PRIVATE ${test_defs})
add_dependencies(bench_latency catsim-host catsim_physics_bullet catsim_idm catsim_gap_truth catsim_path_follower
                 catsim_traffic_metrics catsim_bag_recorder)
add_test(NAME "bench: a tool's subscribe latency runs" COMMAND bench_latency --quick)
set_tests_properties("bench: a tool's subscribe latency runs" PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 600
                     ENVIRONMENT "CATSIM_PLUGIN_PATH=${CATSIM_PLUGIN_BUILD_DIR}")

# Python: step overhead, the paper's run with the Python controller, the ring env and VectorEnv
add_test(NAME "bench: python runs" COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.py --quick)
set_tests_properties("bench: python runs" PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 600 ENVIRONMENT
  "PYTHONPATH=${CATSIM_PYTHON_BUILD_DIR};CATSIM_BUILD_DIR=${PROJECT_BINARY_DIR}")

# the fast car at traffic scale against SUMO (Debian's sumo, when installed) and Bullet
add_test(NAME "bench: traffic scale against SUMO runs" COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_traffic.py --quick)
set_tests_properties("bench: traffic scale against SUMO runs" PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 600 ENVIRONMENT
  "CATSIM_BUILD_DIR=${PROJECT_BINARY_DIR}")

