find_package(GTest REQUIRED)
include(GoogleTest)

include_directories(${CMAKE_CURRENT_SOURCE_DIR})  # support/: what the tests share
set(SWARM_TEST_DEFS SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SWARM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")

# Pure unit tests: no DDS, no processes.
add_executable(swarm_unit_tests
  unit/mission/scenario_test.cpp
  unit/mission/shipped_scenarios_test.cpp
  unit/mission/generator_test.cpp
  unit/coordination/membership_test.cpp
  unit/groundstation/until_test.cpp
  unit/groundstation/console_test.cpp
  unit/app/json_test.cpp
  unit/mission/vehicle_test.cpp
  unit/coordination/allocation_test.cpp
  unit/coordination/election_test.cpp
  unit/coordination/claim_screen_test.cpp
  unit/coordination/duplicate_id_test.cpp
  unit/coordination/scenario_agreement_test.cpp
  unit/tools/campaign_file_test.cpp
  unit/app/process_test.cpp
  unit/app/command_line_test.cpp)
target_link_libraries(swarm_unit_tests PRIVATE swarm::mission swarm::coordination swarm_gs_lib
                                               swarm_campaign_file
                                               GTest::gtest_main)
target_compile_definitions(swarm_unit_tests PRIVATE ${SWARM_TEST_DEFS})
swarm_warnings(swarm_unit_tests)
gtest_discover_tests(swarm_unit_tests DISCOVERY_TIMEOUT 30)

# Physics: pure, deterministic.
add_executable(swarm_physics_tests
  unit/physics/rigid_body_test.cpp
  unit/physics/quadrotor_test.cpp
  unit/physics/environment_test.cpp)
target_link_libraries(swarm_physics_tests PRIVATE swarm::physics GTest::gtest_main)
swarm_warnings(swarm_physics_tests)
gtest_discover_tests(swarm_physics_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

# Control: pure; closed-loop tests fly the full physics.
add_executable(swarm_control_tests
  unit/control/lqr_flatness_test.cpp
  unit/control/controller_test.cpp
  unit/control/trajectory_test.cpp
  unit/control/tuning_test.cpp
  unit/control/formation_test.cpp)
target_link_libraries(swarm_control_tests PRIVATE swarm::control swarm::control_tuning Ceres::ceres
                                                  GTest::gtest_main)
swarm_warnings(swarm_control_tests)
gtest_discover_tests(swarm_control_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

# The agent's brain and the deterministic mission simulation: pure.
add_executable(swarm_brain_tests
  unit/brain/deconfliction_test.cpp
  unit/brain/guidance_test.cpp
  unit/sim/mission_test.cpp
  unit/brain/command_test.cpp
  unit/campaign/campaign_test.cpp
  unit/brain/coverage_publication_test.cpp
  unit/brain/sweep_bound_test.cpp
  unit/ledger/verdict_test.cpp
  unit/brain/energy_test.cpp
  unit/brain/params_test.cpp
  unit/brain/detections_test.cpp
  unit/brain/coverage_publisher_test.cpp
  unit/brain/flight_states_test.cpp
  unit/brain/search_strategy_test.cpp
  unit/brain/squadron_search_test.cpp
  unit/brain/hybrid_search_test.cpp
  unit/brain/rescue_dispatcher_test.cpp
  unit/brain/reallocator_test.cpp
  unit/brain/routes_test.cpp
  unit/brain/task_book_test.cpp
  unit/brain/operator_commands_test.cpp
  unit/brain/peers_test.cpp)
target_link_libraries(swarm_brain_tests PRIVATE swarm::brain swarm::ledger swarm::simulation
                                                swarm::campaign GTest::gtest_main)
target_compile_definitions(swarm_brain_tests PRIVATE ${SWARM_TEST_DEFS})
swarm_warnings(swarm_brain_tests)
gtest_discover_tests(swarm_brain_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)

# Planning: pure.
add_executable(swarm_planning_tests
  unit/planning/patterns_test.cpp
  unit/planning/planning_test.cpp
  unit/planning/turns_test.cpp
  unit/planning/cell_sweep_test.cpp)
target_link_libraries(swarm_planning_tests PRIVATE swarm::planning GTest::gtest_main)
swarm_warnings(swarm_planning_tests)
gtest_discover_tests(swarm_planning_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

# The DDS edge: conversions, CDR round trips, QoS, two participants in one process.
add_executable(swarm_comms_tests
  unit/comms/convert_test.cpp
  unit/comms/rejections_test.cpp
  unit/comms/id_quota_test.cpp
  unit/comms/silence_watch_test.cpp
  unit/comms/comms_test.cpp)
target_link_libraries(swarm_comms_tests PRIVATE swarm::comms swarm::app GTest::gtest_main)
target_compile_definitions(swarm_comms_tests PRIVATE ${SWARM_TEST_DEFS})
swarm_warnings(swarm_comms_tests)
gtest_discover_tests(swarm_comms_tests DISCOVERY_TIMEOUT 30
                     PROPERTIES RESOURCE_LOCK dds_loopback TIMEOUT 60)

# Real processes over real DDS on a private domain.
add_executable(swarm_integration_tests
  integration/process_util.cpp
  integration/cli_test.cpp
  integration/console_test.cpp
  integration/faults_test.cpp
  integration/mission_test.cpp
  integration/swarm_test.cpp)
target_link_libraries(swarm_integration_tests PRIVATE swarm::mission nlohmann_json::nlohmann_json
                                                      GTest::gtest_main)
target_compile_definitions(swarm_integration_tests PRIVATE ${SWARM_TEST_DEFS})
swarm_warnings(swarm_integration_tests)
add_dependencies(swarm_integration_tests swarm_agent swarm_gs swarm_launch swarm_faults)
gtest_discover_tests(swarm_integration_tests DISCOVERY_TIMEOUT 30
                     PROPERTIES RESOURCE_LOCK dds_loopback TIMEOUT 120)

# Across hosts on a laboratory network of namespaces (skips where they cannot be made).
add_executable(swarm_multihost_tests integration/process_util.cpp integration/multihost_test.cpp)
target_link_libraries(swarm_multihost_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(swarm_multihost_tests PRIVATE ${SWARM_TEST_DEFS})
swarm_warnings(swarm_multihost_tests)
add_dependencies(swarm_multihost_tests swarm_agent swarm_gs swarm_launch swarm_discovery)
gtest_discover_tests(swarm_multihost_tests DISCOVERY_TIMEOUT 30
                     PROPERTIES RESOURCE_LOCK dds_loopback TIMEOUT 200)

# DDS-Security: the PKI swarm_pki makes, outsiders shut out, grants, a secured mission.
add_executable(swarm_security_tests integration/security_test.cpp integration/hostile_test.cpp)
target_link_libraries(swarm_security_tests PRIVATE swarm::comms swarm::app swarm::mission
                                                   nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(swarm_security_tests PRIVATE ${SWARM_TEST_DEFS})
swarm_warnings(swarm_security_tests)
add_dependencies(swarm_security_tests swarm_pki swarm_agent swarm_gs swarm_launch)
gtest_discover_tests(swarm_security_tests DISCOVERY_TIMEOUT 30
                     PROPERTIES RESOURCE_LOCK dds_loopback TIMEOUT 200)

# The laboratory network of namespaces (skips where this process may not make them).
add_executable(swarm_netlab_tests integration/netlab_test.cpp)
target_link_libraries(swarm_netlab_tests PRIVATE swarm_netlab GTest::gtest_main)
swarm_warnings(swarm_netlab_tests)
gtest_discover_tests(swarm_netlab_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)

# The dependency rule, at the source level: pure core code includes no DDS header.
# The short fault campaign of the CI: a few hundred seeds of mixed faults in deterministic
# simulation, every invariant checked (tools/run.sh campaign runs the long one).
# The campaigns refuse to write over an earlier run: each ctest starts from empty directories.
add_test(NAME faults.clean_outputs COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_BINARY_DIR}/faults)
set_tests_properties(faults.clean_outputs PROPERTIES FIXTURES_SETUP faults_out)
add_test(NAME faults.short_sim_campaign
         COMMAND swarm_faults sim --campaign ${PROJECT_SOURCE_DIR}/tools/campaigns/mixed_small.yaml
                 --seeds 200 --quiet --out ${CMAKE_BINARY_DIR}/faults/short_sim)
set_tests_properties(faults.short_sim_campaign PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED faults_out)
# And the mission fuzzed: 16 random scenarios in deterministic simulation, every invariant
# required (separation and completion too: seeds 1-400 held them all, docs/faults.md).
add_test(NAME faults.short_fuzz
         COMMAND swarm_faults fuzz --count 16 --quiet --out ${CMAKE_BINARY_DIR}/faults/short_fuzz)
set_tests_properties(faults.short_fuzz PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED faults_out)
# Its slowest searches are written out with their replays: each replays to the same search time.
add_test(NAME faults.short_fuzz_slowest_replay
         COMMAND ${CMAKE_COMMAND} -DFUZZ_JSON=${CMAKE_BINARY_DIR}/faults/short_fuzz/fuzz.json
                 -DSWARM_SIM=$<TARGET_FILE:swarm_sim> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_fuzz_replays.cmake)
set_tests_properties(faults.short_fuzz_slowest_replay PROPERTIES TIMEOUT 300 DEPENDS faults.short_fuzz
                     FIXTURES_REQUIRED faults_out)
# And a few real-process runs: agents and a ground station on loopback DDS (a domain of its own).
add_test(NAME faults.short_live_campaign
         COMMAND swarm_faults run --campaign ${PROJECT_SOURCE_DIR}/tools/campaigns/live_small.yaml
                 --runs 3 --domain 77 --out ${CMAKE_BINARY_DIR}/faults/short_live)
set_tests_properties(faults.short_live_campaign PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED faults_out)
# And two on a laboratory network of namespaces, a host per process: a partition and a lossy
# network in every run (skipped where this process may not make namespaces).
add_test(NAME faults.short_netns_campaign
         COMMAND swarm_faults run --campaign ${PROJECT_SOURCE_DIR}/tools/campaigns/live_netns.yaml
                 --runs 2 --netns --domain 79 --out ${CMAKE_BINARY_DIR}/faults/short_netns)
set_tests_properties(faults.short_netns_campaign PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                                                     FIXTURES_REQUIRED faults_out)

# The search's speed ratchet: chapter 6's deterministic cases, each search time over its lower
# bound at or under the ceiling tools/repro/ch6.cpp keeps (the ratio last measured).
add_test(NAME search_speed.ch6_ratchet
         COMMAND swarm_repro ch6 --out ${CMAKE_BINARY_DIR}/search_speed)
set_tests_properties(search_speed.ch6_ratchet PROPERTIES TIMEOUT 300)

add_test(NAME dependency_rule.pure_sources_include_no_dds
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_pure_sources.cmake)

# Formatting: our sources match .clang-format.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format.clang_format
           COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${CLANG_FORMAT}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
endif()

# Benchmarks (run by hand, see docs/benchmarks.md).
if(SWARM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(swarm_bench_physics bench/physics_bench.cpp)
  target_link_libraries(swarm_bench_physics PRIVATE swarm::physics benchmark::benchmark)
  swarm_warnings(swarm_bench_physics)
endif()
if(SWARM_BUILD_BENCHMARKS)
  add_executable(swarm_bench_control bench/control_bench.cpp)
  target_link_libraries(swarm_bench_control PRIVATE swarm::control benchmark::benchmark)
  swarm_warnings(swarm_bench_control)
endif()
if(SWARM_BUILD_BENCHMARKS)
  add_executable(swarm_bench_planning bench/planning_bench.cpp)
  target_link_libraries(swarm_bench_planning PRIVATE swarm::planning swarm::coordination
                                                     benchmark::benchmark)
  swarm_warnings(swarm_bench_planning)
endif()
