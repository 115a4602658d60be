add_executable(swarm_agent main.cpp agent_node.cpp)
target_link_libraries(swarm_agent PRIVATE swarm::app swarm::simulation spdlog::spdlog)
swarm_warnings(swarm_agent)
