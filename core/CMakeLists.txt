# The core library, one target per area. Only swarm::comms may link Fast DDS; the check at the
# end of this file fails the configure step if a pure target reaches it.

add_library(swarm_types STATIC src/types/names.cpp)
add_library(swarm::types ALIAS swarm_types)
target_include_directories(swarm_types PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_types PUBLIC Eigen3::Eigen)
swarm_warnings(swarm_types)

add_library(swarm_physics STATIC src/physics/airframe.cpp src/physics/battery.cpp
                                 src/physics/faults.cpp src/physics/motor.cpp
                                 src/physics/quadrotor.cpp src/physics/terrain.cpp
                                 src/physics/sensors.cpp src/physics/wind.cpp)
add_library(swarm::physics ALIAS swarm_physics)
target_include_directories(swarm_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_physics PUBLIC Eigen3::Eigen)
swarm_warnings(swarm_physics)

add_library(swarm_control STATIC src/control/controller.cpp src/control/flatness.cpp
                                 src/control/formation.cpp
                                 src/control/lqr.cpp src/control/obstacles.cpp
                                 src/control/path_optimizer.cpp src/control/trajectory.cpp)
add_library(swarm::control ALIAS swarm_control)
target_link_libraries(swarm_control PUBLIC swarm::physics Eigen3::Eigen PRIVATE Ceres::ceres)
swarm_warnings(swarm_control)

# Gain tuning pulls in pagmo (and Boost); only tools and tests that tune link it.
add_library(swarm_control_tuning STATIC src/control/tuning.cpp)
add_library(swarm::control_tuning ALIAS swarm_control_tuning)
target_link_libraries(swarm_control_tuning PUBLIC swarm::control PRIVATE Pagmo::pagmo)
swarm_warnings(swarm_control_tuning)

add_library(swarm_planning STATIC src/planning/coverage.cpp src/planning/geometry.cpp
                                  src/planning/partition.cpp src/planning/patterns.cpp
                                  src/planning/rescue.cpp src/planning/sensor.cpp
                                  src/planning/turns.cpp src/planning/cell_sweep.cpp)
add_library(swarm::planning ALIAS swarm_planning)
target_link_libraries(swarm_planning PUBLIC swarm::physics Eigen3::Eigen)
swarm_warnings(swarm_planning)

add_library(swarm_coordination STATIC src/coordination/allocation.cpp
                                       src/coordination/election.cpp
                                       src/coordination/claim_screen.cpp
                                       src/coordination/duplicate_id.cpp
                                       src/coordination/scenario_agreement.cpp
                                       src/coordination/election_swarm.cpp
                                       src/coordination/membership.cpp)
add_library(swarm::coordination ALIAS swarm_coordination)
target_link_libraries(swarm_coordination PUBLIC swarm::types swarm::planning)
swarm_warnings(swarm_coordination)

add_library(swarm_mission STATIC src/mission/scenario.cpp src/mission/yaml_checker.cpp
                                 src/mission/vehicle.cpp
                                 src/mission/generator.cpp)
add_library(swarm::mission ALIAS swarm_mission)
target_link_libraries(swarm_mission PUBLIC swarm::types swarm::coordination swarm::physics
                                    swarm::planning PRIVATE yaml-cpp)
swarm_warnings(swarm_mission)

add_library(swarm_brain STATIC src/brain/brain.cpp src/brain/deconfliction.cpp src/brain/guidance.cpp
                               src/brain/sweep_bound.cpp src/brain/energy.cpp src/brain/params.cpp src/brain/io.cpp
                               src/brain/detections.cpp src/brain/coverage_publisher.cpp
                               src/brain/flight_states.cpp
                               src/brain/search_strategy.cpp src/brain/squadron_search.cpp
                               src/brain/hybrid_search.cpp src/brain/rescue_dispatcher.cpp
                               src/brain/reallocator.cpp src/brain/routes.cpp
                               src/brain/task_book.cpp src/brain/operator_commands.cpp
                               src/brain/peers.cpp)
add_library(swarm::brain ALIAS swarm_brain)
target_link_libraries(swarm_brain PUBLIC swarm::mission swarm::control swarm::coordination
                                         swarm::planning swarm::physics swarm::types)
swarm_warnings(swarm_brain)

# The ground station's ledger of a mission (what it heard, the verdict): pure.
add_library(swarm_ledger STATIC src/ledger/tracker.cpp src/ledger/verdict.cpp)
add_library(swarm::ledger ALIAS swarm_ledger)
target_link_libraries(swarm_ledger PUBLIC swarm::brain swarm::mission swarm::planning swarm::types)
swarm_warnings(swarm_ledger)

# The deterministic simulation driver: agents' brains, controllers and airframes over a
# simulated network, in lockstep.
add_library(swarm_simulation STATIC src/sim/runner.cpp src/sim/mission_sim.cpp)
add_library(swarm::simulation ALIAS swarm_simulation)
target_link_libraries(swarm_simulation PUBLIC swarm::brain swarm::ledger swarm::control swarm::mission
                                       swarm::coordination)
swarm_warnings(swarm_simulation)

# Fault campaigns: drawing a run's faults, running it in simulation, judging the invariants.
add_library(swarm_campaign STATIC src/campaign/campaign.cpp src/campaign/seed_run.cpp)
add_library(swarm::campaign ALIAS swarm_campaign)
target_link_libraries(swarm_campaign PUBLIC swarm::simulation swarm::ledger swarm::mission)
swarm_warnings(swarm_campaign)

add_library(swarm_comms STATIC src/comms/addressed_filter.cpp src/comms/convert.cpp src/comms/id_quota.cpp src/comms/node.cpp src/comms/pubsub.cpp
                               src/comms/rejections.cpp src/comms/silence_watch.cpp src/comms/static_discovery.cpp
                               src/comms/qos.cpp src/comms/security.cpp)
add_library(swarm::comms ALIAS swarm_comms)
target_link_libraries(swarm_comms PUBLIC swarm::types swarm::idl fastrtps fastcdr)
swarm_warnings(swarm_comms)

# --- Dependency rule: pure targets never reach Fast DDS, directly or through another target.
set(SWARM_PURE_TARGETS swarm_types swarm_physics swarm_control swarm_control_tuning swarm_planning
                       swarm_coordination swarm_mission swarm_brain swarm_ledger swarm_simulation
                       swarm_campaign)
set(SWARM_PURE_TARGETS ${SWARM_PURE_TARGETS} PARENT_SCOPE)
set(SWARM_FORBIDDEN_IN_PURE fastrtps fastcdr swarm_idl swarm::idl swarm_comms swarm::comms)

function(swarm_collect_links target out_var)
  set(seen ${${out_var}})
  if(TARGET ${target})
    get_target_property(real ${target} ALIASED_TARGET)
    if(real)
      set(target ${real})
    endif()
    get_target_property(links ${target} LINK_LIBRARIES)
    get_target_property(ilinks ${target} INTERFACE_LINK_LIBRARIES)
    foreach(dep IN LISTS links ilinks)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      if(dep AND NOT dep MATCHES "-NOTFOUND$" AND NOT dep IN_LIST seen)
        list(APPEND seen ${dep})
        set(${out_var} ${seen})
        swarm_collect_links(${dep} ${out_var})
        set(seen ${${out_var}})
      endif()
    endforeach()
  endif()
  set(${out_var} ${seen} PARENT_SCOPE)
endfunction()

foreach(pure IN LISTS SWARM_PURE_TARGETS)
  set(closure)
  swarm_collect_links(${pure} closure)
  foreach(bad IN LISTS SWARM_FORBIDDEN_IN_PURE)
    if(bad IN_LIST closure)
      message(FATAL_ERROR "Dependency rule broken: pure core target ${pure} links ${bad}. "
                          "Only swarm::comms may link Fast DDS.")
    endif()
  endforeach()
endforeach()
