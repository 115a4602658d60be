# The laboratory network of namespaces, for the launcher, the fault harness and the tests.
add_library(swarm_netlab STATIC netlab/netlab.cpp)
target_include_directories(swarm_netlab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/netlab/include)
target_link_libraries(swarm_netlab PUBLIC swarm::app)
swarm_warnings(swarm_netlab)

add_library(swarm_launch_lib STATIC launch/supervisor.cpp launch/placement.cpp)
target_include_directories(swarm_launch_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/launch)
target_link_libraries(swarm_launch_lib PUBLIC swarm::app swarm::mission PRIVATE yaml-cpp)
swarm_warnings(swarm_launch_lib)

add_executable(swarm_launch launch/main.cpp launch/local.cpp launch/placed.cpp launch/supervise.cpp)
target_link_libraries(swarm_launch PRIVATE swarm_launch_lib swarm_netlab)
swarm_warnings(swarm_launch)

add_executable(swarm_discovery discovery/main.cpp)
target_link_libraries(swarm_discovery PRIVATE swarm::app)
swarm_warnings(swarm_discovery)

add_executable(swarm_pki pki/main.cpp)
target_link_libraries(swarm_pki PRIVATE swarm::app)
swarm_warnings(swarm_pki)

add_executable(swarm_airframes airframes/main.cpp)
target_link_libraries(swarm_airframes PRIVATE swarm::physics)
swarm_warnings(swarm_airframes)

add_executable(swarm_tune tune/main.cpp)
target_link_libraries(swarm_tune PRIVATE swarm::app swarm::control_tuning)
swarm_warnings(swarm_tune)

add_executable(swarm_repro repro/main.cpp repro/ch3.cpp repro/ch4.cpp repro/ch5.cpp
                           repro/ch6.cpp)
target_link_libraries(swarm_repro PRIVATE swarm::app swarm::control swarm::planning
                                          swarm::coordination swarm::simulation)
target_compile_definitions(swarm_repro PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
swarm_warnings(swarm_repro)

if(SWARM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

add_executable(swarm_sim sim/main.cpp)
target_link_libraries(swarm_sim PRIVATE swarm::app swarm::simulation)
swarm_warnings(swarm_sim)

# Campaign files: a library of their own, for the harness and its fuzzer.
add_library(swarm_campaign_file STATIC faults/campaign_file.cpp)
target_include_directories(swarm_campaign_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/faults)
target_link_libraries(swarm_campaign_file PUBLIC swarm::campaign swarm::mission PRIVATE swarm::app yaml-cpp)
swarm_warnings(swarm_campaign_file)

add_executable(swarm_faults faults/main.cpp faults/sim.cpp faults/live.cpp faults/live_judge.cpp faults/stats.cpp
                            faults/fuzz.cpp faults/kill.cpp)
target_link_libraries(swarm_faults PRIVATE swarm::app swarm::campaign swarm_campaign_file
                                           swarm_launch_lib swarm_netlab yaml-cpp Threads::Threads)
swarm_warnings(swarm_faults)
