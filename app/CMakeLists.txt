# swarm::app: what the agent, the ground station and the tools share at the process edge:
# signals, clocks, the DDS command-line options and node configuration, run directories, the JSON
# forms of the records, SVG charts and the listener inbox. It may use the core (comms, mission,
# brain); the core never links it, and it never links a tools/ target.
add_library(swarm_app STATIC src/process.cpp src/json.cpp src/svg.cpp src/command_line.cpp)
add_library(swarm::app ALIAS swarm_app)
target_include_directories(swarm_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_app PUBLIC swarm::comms swarm::mission swarm::brain swarm::ledger CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
swarm_warnings(swarm_app)
