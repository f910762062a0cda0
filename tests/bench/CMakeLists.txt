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
target_link_libraries(bench_vehicles PRIVATE catsim_core_internal catsim_physics_core)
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
