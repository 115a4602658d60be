// What both kinds of launch do with their children: supervise them until the ground station
// ends, report how each ended, refuse a run directory that holds a run, and clean the shared
// memory that killed processes leave behind.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "supervisor.hpp"

namespace swarm::launch {

/// How each child ended, printed and written to run_dir/launch.json. @returns whether every
/// one ended cleanly.
bool ReportExits(const Supervisor& sup, const std::string& run_dir);
/// Waits for the ground station to end: tells of children that end early, stops the ground
/// station on Ctrl-C (which ends the mission), and runs `each` every 50 ms. Then stops the rest.
void SuperviseUntilGroundStationEnds(Supervisor* sup,
                                     std::size_t gs_index,
                                     const std::function<void()>& each);
/// A run directory is never reused: true (and the reason on stderr) if it holds a run.
bool HoldsARun(const std::string& run_dir);
/// Shared memory segments of processes killed with SIGKILL stay in /dev/shm and can stop later
/// runs from matching; the Fast DDS tool removes those whose owner is gone.
void CleanStaleSharedMemory();
/// The ground station's exit code when it failed, else 0 when every child ended cleanly, else
/// 1.
int LaunchExitCode(const Supervisor& sup, std::size_t gs_index, bool all_clean);

}  // namespace swarm::launch
