find_package(Catch2 2 REQUIRED)
include(Catch)

add_subdirectory(kernel_plugins)

add_library(catsim_test_main OBJECT support/catch_main.cpp)
target_link_libraries(catsim_test_main PUBLIC Catch2::Catch2)

set(test_defs
  CATSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  CATSIM_TEST_PLUGIN_DIR="${CATSIM_TEST_PLUGIN_DIR}"
  CATSIM_PLUGIN_DIR="${CATSIM_PLUGIN_BUILD_DIR}"
  CATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CATSIM_VERSION="${PROJECT_VERSION}"
  CATSIM_HOST_MIMALLOC=${CATSIM_HOST_MIMALLOC})

# unit tests: no broker, run in parallel
add_executable(catsim_unit_tests core/test_names.cpp core/test_sched.cpp core/test_gate.cpp core/test_scenario.cpp core/test_plugin_index.cpp sdk/test_strings.cpp
                                 core/test_scenario_fuzz.cpp sdk/test_codec.cpp sdk/test_world.cpp sdk/test_ros2_types.cpp
                                 sdk/test_ros2_cdr.cpp)
find_library(FASTCDR_LIBRARY fastcdr REQUIRED)  # eProsima Fast-CDR: the other CDR implementation the tests hold ours to
target_link_libraries(catsim_unit_tests PRIVATE catsim_test_main catsim_core_internal catsim::world catsim::road catsim::scene catsim::ros2
                                                ${FASTCDR_LIBRARY})
target_compile_definitions(catsim_unit_tests PRIVATE ${test_defs})
add_dependencies(catsim_unit_tests catsim_stepvel catsim_counter catsim_probe catsim_physics_bullet catsim_bag_recorder)
catch_discover_tests(catsim_unit_tests TEST_PREFIX "unit: ")

# everything that runs a broker shares one lock: iceoryx allows one per machine
add_executable(catsim_integration_tests integration/test_host.cpp integration/test_bad_input.cpp
                                        integration/test_faults.cpp integration/test_sensors.cpp
                                        integration/test_experiments.cpp integration/test_scale.cpp integration/test_control.cpp
                                        tools/test_catsim_topic.cpp
                                        tools/test_catsim_sweep.cpp)
target_link_libraries(catsim_integration_tests PRIVATE catsim_test_main catsim::bag)
target_include_directories(catsim_integration_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include)
target_compile_definitions(catsim_integration_tests PRIVATE ${test_defs})
add_dependencies(catsim_integration_tests catsim-host catsim-topic catsim-bag catsim-plot catsim_stepvel catsim_slow catsim_listener catsim_spread
                 catsim_physics_bullet catsim_bag_recorder catsim_bag_player catsim_laser catsim_distance_estimator
                 catsim_lidar3d catsim_camera catsim_velinjector catsim_velocity_control catsim_obstaclestopper
                 catsim_idm catsim_ovm catsim_follower_stopper catsim_pi_saturation catsim_path_follower catsim_gap_truth
                 catsim_traffic_metrics catsim_plotter catsim-sweep catsim_external_sync external_velocity
                 catsim_physics_kinematic catsim_python)
catch_discover_tests(catsim_integration_tests TEST_PREFIX "integration: " PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 300)

add_executable(catsim_bag_tests tools/test_catsim_bag.cpp tools/test_catsim_plot.cpp)
target_link_libraries(catsim_bag_tests PRIVATE catsim_test_main catsim::bag catsim::plot PkgConfig::CAIRO)
target_include_directories(catsim_bag_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include)
target_compile_definitions(catsim_bag_tests PRIVATE ${test_defs})
add_dependencies(catsim_bag_tests catsim-host catsim-bag catsim-plot catsim_bag_recorder catsim_bag_player
                 catsim_plotter catsim_physics_bullet catsim_stepvel catsim_counter catsim_probe)
catch_discover_tests(catsim_bag_tests TEST_PREFIX "tools: " PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 300)

add_executable(catsim_plugin_tests plugins/stepvel/test_stepvel.cpp plugins/physics_bullet/test_physics.cpp
                                   plugins/physics_bullet/test_physics_host.cpp plugins/laser/test_laser.cpp
                                   plugins/camera/test_camera.cpp plugins/lidar3d/test_lidar3d.cpp
                                   plugins/velinjector/test_velinjector.cpp plugins/controllers/test_laws.cpp
                                   plugins/physics_kinematic/test_kinematic.cpp
                                   plugins/path_follower/test_path_follower.cpp plugins/gap_truth/test_gap_truth.cpp
                                   plugins/traffic_metrics/test_traffic_metrics.cpp sdk/test_channels.cpp)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)  # figures and camera frames as PNG
target_link_libraries(catsim_plugin_tests PRIVATE catsim_test_main catsim::testing PkgConfig::CAIRO)
target_compile_definitions(catsim_plugin_tests PRIVATE ${test_defs})
add_dependencies(catsim_plugin_tests catsim_stepvel catsim_physics_bullet catsim_physics_kinematic catsim_state_dump catsim_laser
                 catsim_distance_estimator catsim_lidar3d catsim_camera catsim_velinjector catsim_velocity_control
                 catsim_obstaclestopper catsim_idm catsim_ovm catsim_follower_stopper catsim_pi_saturation
                 catsim_path_follower catsim_gap_truth catsim_traffic_metrics catsim-host catsim-topic)
catch_discover_tests(catsim_plugin_tests TEST_PREFIX "plugins: " PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 300)

# the message types against Debian's ROS 1 message packages
add_executable(catsim_msg_samples sdk/msg_samples.cpp)
target_link_libraries(catsim_msg_samples PRIVATE catsim::sdk)
add_test(NAME "sdk: message types match ROS 1 (python3-*-msgs)"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sdk/check_ros_msgs.py $<TARGET_FILE:catsim_msg_samples>)

# install, build the SDK example out of tree, run it in the installed host
add_test(NAME "sdk: a third-party plugin builds, tests and installs against the installed SDK"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk/out_of_tree.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("sdk: a third-party plugin builds, tests and installs against the installed SDK"
                     PROPERTIES RESOURCE_LOCK iceoryx TIMEOUT 600)

# a sweep as a Slurm job array on a one-node cluster the script starts and stops
add_test(NAME "tools: catsim-sweep --slurm on a one-node cluster gives the local sweep's results.csv"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/slurm_sweep.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
set_tests_properties("tools: catsim-sweep --slurm on a one-node cluster gives the local sweep's results.csv"
                     PROPERTIES ENVIRONMENT "CATSIM_PLUGIN_PATH=${CATSIM_PLUGIN_BUILD_DIR}" TIMEOUT 300)

# ros1_bridge against real ROS 1: a roscpp node built here (skipped where Debian's roscpp is absent)
pkg_check_modules(ROSNODE IMPORTED_TARGET roscpp geometry_msgs std_msgs)
if(ROSNODE_FOUND AND TARGET catsim_ros1_bridge)
  add_executable(catsim_test_velocity_node plugins/ros1_bridge/velocity_node.cpp)
  target_link_libraries(catsim_test_velocity_node PRIVATE PkgConfig::ROSNODE)
  add_dependencies(catsim_test_velocity_node catsim_ros1_bridge catsim-host catsim_velocity_control)
  add_test(NAME "plugins: ros1_bridge: a roscpp node drives the ego; rostopic sees the bridged topics; faults"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugins/ros1_bridge/ros_bridge.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                   ${PROJECT_SOURCE_DIR} $<TARGET_FILE:catsim_test_velocity_node>)
  set_tests_properties("plugins: ros1_bridge: a roscpp node drives the ego; rostopic sees the bridged topics; faults"
                       PROPERTIES TIMEOUT 600 ENVIRONMENT "CATSIM_PLUGIN_PATH=${CATSIM_PLUGIN_BUILD_DIR}")
endif()

# the SDK's external-controller example, built here for the lock-step test
add_subdirectory(${PROJECT_SOURCE_DIR}/sdk/examples/external_velocity ${PROJECT_BINARY_DIR}/examples/external_velocity)
set_target_properties(external_velocity PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
add_subdirectory(${PROJECT_SOURCE_DIR}/sdk/examples/embed_cruise ${PROJECT_BINARY_DIR}/examples/embed_cruise)
set_target_properties(embed_cruise PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
add_test(NAME "sdk: embed_cruise runs a scenario inside itself and holds 8 m/s" COMMAND embed_cruise 8 20)
set_tests_properties("sdk: embed_cruise runs a scenario inside itself and holds 8 m/s"
                     PROPERTIES ENVIRONMENT "CATSIM_PLUGIN_PATH=${CATSIM_PLUGIN_BUILD_DIR}"
                                PASS_REGULAR_EXPRESSION "ended: duration at 20.00 s, speed 8.0")

# catsim-view through real processes: a Foxglove client in node, headless Chromium (Playwright)
if(CATSIM_VIEW_PAGE_BUILT)
  function(catsim_viewer_test name script)
    add_test(NAME "tools: catsim-view: ${name}" COMMAND ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/viewer/${script} ${ARGN})
    set_tests_properties("tools: catsim-view: ${name}" PROPERTIES TIMEOUT 300 ENVIRONMENT
      "CATSIM_PLUGIN_PATH=${CATSIM_PLUGIN_BUILD_DIR};CATSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};CATSIM_SOURCE=${PROJECT_SOURCE_DIR};CATSIM_VIEW_WEB=${PROJECT_SOURCE_DIR}/tools/catsim-view/web;CATSIM_BUILD=${PROJECT_BINARY_DIR}")
  endfunction()
  catsim_viewer_test("a Foxglove client decodes /ego/odom as catsim-topic echo shows it; rate caps" protocol.mjs)
  catsim_viewer_test("headless Chromium draws two cars at the host's poses; pause, step, resume the host" browser.mjs)
  catsim_viewer_test("a bag plays the live run's frames byte for byte; the page seeks and steps it" bag.mjs)
  catsim_viewer_test("refuses paths, frames, subprotocols and clients beyond its limits; loopback unless --bind" security.mjs)
  # (it also starts a plain host for a scenario, which no other plain host may run beside)
  set_tests_properties("tools: catsim-view: refuses paths, frames, subprotocols and clients beyond its limits; loopback unless --bind"
                       PROPERTIES RESOURCE_LOCK iceoryx)
  catsim_viewer_test("a run's bag is byte-identical alone, watched and with a killed viewer" identical.mjs)
  catsim_viewer_test("a watched run writes into runs/view/NAME, never over the scenario's results; no argument attaches" outputs.mjs)
  set_tests_properties("tools: catsim-view: a watched run writes into runs/view/NAME, never over the scenario's results; no argument attaches"
                       PROPERTIES RESOURCE_LOCK iceoryx)
  # the README's own commands start plain (not isolated) hosts: one broker on the machine
  catsim_viewer_test("the README's commands: the paper and the ring road at real time, screenshots" docs.mjs)
  set_tests_properties("tools: catsim-view: the README's commands: the paper and the ring road at real time, screenshots"
                       PROPERTIES RESOURCE_LOCK "iceoryx;viewer-load")
  # every command block of every README, as written (plain hosts, the viewer on its default port)
  add_test(NAME "docs: every command of every README's sh blocks runs as written, or names the test that runs it"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_commands.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties("docs: every command of every README's sh blocks runs as written, or names the test that runs it"
                       PROPERTIES RESOURCE_LOCK "iceoryx;viewer-load" TIMEOUT 1800)
endif()

# the Python package, by Debian's pytest and interpreter (plugin python, catsim.Host, catsim.gym,
# the learning example); the tests that start hosts with a broker share the iceoryx lock (BROKER)
function(catsim_python_test name file)
  cmake_parse_arguments(T "BROKER" "" "" ${ARGN})
  add_test(NAME "python: ${name}"
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/${file})
  set_tests_properties("python: ${name}" PROPERTIES TIMEOUT 900 ENVIRONMENT
    "PYTHONPATH=${CATSIM_PYTHON_BUILD_DIR};CATSIM_BUILD_DIR=${PROJECT_BINARY_DIR};CATSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(T_BROKER)
    set_tests_properties("python: ${name}" PROPERTIES RESOURCE_LOCK iceoryx)
  endif()
endfunction()
catsim_python_test("catsim.msg: every SDK type a class, arrays as numpy, the codec both ways" test_messages.py)
catsim_python_test("catsim.Host: catsim-host's run and bag, stepped, its channels both ways" test_host.py BROKER)
catsim_python_test("plugin python: the tutorial's law gives the C++ bag byte for byte, bad code is one line" test_plugin.py BROKER)
# (these two keep both cores busy: they take the lock too, so no timed test of a broker runs beside them)
catsim_python_test("catsim.gym: Gymnasium's signature, same seed same observations, VectorEnv" test_gym.py BROKER)
catsim_python_test("ars_ring.py: a short Augmented Random Search improves its return" test_ars.py BROKER)

add_subdirectory(bench)

# the tree tells the architecture: what may include what (CONTRIBUTING.md, "Layout")
add_test(NAME "layout: plugins, examples and tools include only what the architecture allows"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout.py ${PROJECT_SOURCE_DIR})
# no program hands text to a shell; every test name reaches ctest whole
add_test(NAME "layout: build-tree programs and plugins never load a library from the folder they run in"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_runpath.py ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties("layout: build-tree programs and plugins never load a library from the folder they run in"
                     PROPERTIES TIMEOUT 300)
add_test(NAME "layout: no source hands text to a shell, and no test name is cut by ctest"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_sources.py ${PROJECT_SOURCE_DIR})

# ROS 2 on the wire: catsim::ros2 (Cyclone DDS) against Fast-DDS with fastddsgen's types for ROS 2's
# IDL, in a network namespace with only loopback
find_program(FASTDDSGEN fastddsgen)
find_package(fastrtps QUIET)
set(cross_vendor "sdk: ROS 2 on the wire, catsim on Cyclone DDS and a Fast-DDS program exchange Odometry both ways")
if(FASTDDSGEN AND fastrtps_FOUND)
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/fastdds_gen)
  add_custom_command(OUTPUT ${gen}/odometry.cxx ${gen}/odometryPubSubTypes.cxx
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
                     COMMAND ${FASTDDSGEN} -replace -d ${gen} ${CMAKE_CURRENT_SOURCE_DIR}/sdk/ros2/odometry.idl
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sdk/ros2/odometry.idl)
  add_executable(fastdds_node sdk/ros2/fastdds_node.cpp ${gen}/odometry.cxx ${gen}/odometryPubSubTypes.cxx)
  target_include_directories(fastdds_node PRIVATE ${gen})
  target_link_libraries(fastdds_node PRIVATE fastrtps fastcdr)
  target_compile_options(fastdds_node PRIVATE -w)  # generated code
  add_executable(catsim_ros2_odometry sdk/ros2/catsim_ros2_odometry.cpp)
  target_link_libraries(catsim_ros2_odometry PRIVATE catsim::ros2)
  add_test(NAME "${cross_vendor}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk/ros2/cross_vendor.sh
           $<TARGET_FILE:catsim_ros2_odometry> $<TARGET_FILE:fastdds_node>)
  set_tests_properties("${cross_vendor}" PROPERTIES TIMEOUT 180)
  set(bridge2 "plugins: ros2_bridge, Fast-DDS nodes read the ego's odometry, laser, /tf and /clock and drive it through /ego/cmd_vel")
  add_test(NAME "${bridge2}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugins/ros2_bridge/ros2_bridge.sh
           ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} $<TARGET_FILE:fastdds_node>)
  set_tests_properties("${bridge2}" PROPERTIES TIMEOUT 180 ENVIRONMENT "CATSIM_PLUGIN_PATH=${CATSIM_PLUGIN_BUILD_DIR}")
  set(paper2 "plugins: ros2_bridge, the paper with a Fast-DDS node as controller: lock step is the plugin's bag, free-running follows, ros_discovery_info, faults")
  add_test(NAME "${paper2}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugins/ros2_bridge/paper_ros2.sh ${PROJECT_SOURCE_DIR}
           ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} $<TARGET_FILE:fastdds_node>)
  set_tests_properties("${paper2}" PROPERTIES TIMEOUT 300 ENVIRONMENT "CATSIM_PLUGIN_PATH=${CATSIM_PLUGIN_BUILD_DIR}")
else()
  add_test(NAME "${cross_vendor}" COMMAND /usr/bin/python3 -c
           "import sys; sys.exit('fastddsgen or libfastrtps-dev is missing (apt-get install fastddsgen libfastrtps-dev)')")
endif()

# ROS 2's lock-step period against ROS 1's and the plugin's (a script: it runs nodes of both)
if(TARGET fastdds_node)
  configure_file(bench/bench_ros2.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/bench_ros2 @ONLY
                 FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  add_test(NAME "bench: ROS 2 lock-step period runs" COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/bench_ros2 --quick)
  set_tests_properties("bench: ROS 2 lock-step period runs" PROPERTIES TIMEOUT 300
                       ENVIRONMENT "CATSIM_PLUGIN_PATH=${CATSIM_PLUGIN_BUILD_DIR}")
endif()
