add_library(swarm_gs_lib STATIC console_model.cpp map_view.cpp report.cpp roster.cpp)
target_include_directories(swarm_gs_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_gs_lib PUBLIC swarm::app swarm::brain swarm::coordination swarm::mission)
swarm_warnings(swarm_gs_lib)

add_executable(swarm_gs main.cpp)
target_link_libraries(swarm_gs PRIVATE swarm_gs_lib spdlog::spdlog)
swarm_warnings(swarm_gs)
