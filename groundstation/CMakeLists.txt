add_library(swarm_gs_lib STATIC command_bus.cpp console_model.cpp listeners.cpp map_view.cpp
                         replay.cpp report.cpp roster.cpp scripted.cpp)
target_include_directories(swarm_gs_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_gs_lib PUBLIC swarm::app swarm::ledger swarm::coordination swarm::mission
                                   PRIVATE spdlog::spdlog)
swarm_warnings(swarm_gs_lib)

# The terminal front end (curses), and what drives it: the live station and the replay.
set(CURSES_NEED_NCURSES TRUE)
find_package(Curses REQUIRED)
add_library(swarm_gs_console STATIC console_ui.cpp replay_session.cpp station.cpp)
target_include_directories(swarm_gs_console PRIVATE ${CURSES_INCLUDE_DIRS})
target_link_libraries(swarm_gs_console PUBLIC swarm_gs_lib PRIVATE ${CURSES_LIBRARIES} spdlog::spdlog)
swarm_warnings(swarm_gs_console)

add_executable(swarm_gs main.cpp)
target_link_libraries(swarm_gs PRIVATE swarm_gs_console spdlog::spdlog)
swarm_warnings(swarm_gs)
