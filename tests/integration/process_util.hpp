// Helpers for tests that run the real programs: spawn, wait, read their files.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace swarm::testing {

std::string Bin(const std::string& program);      ///< path of a built program
std::string Source(const std::string& relative);  ///< path inside the source tree
std::string TempDir(const std::string& name);     ///< a fresh, empty directory

/// Starts argv with stdout and stderr appended to out_path.
pid_t Spawn(const std::vector<std::string>& argv, const std::string& out_path);
/// Waits for pid; returns its exit code, 128 + signal if a signal ended it, or -1 on timeout.
int WaitExit(pid_t pid, double timeout_s);
/// True while pid exists and is not a zombie.
bool Alive(pid_t pid);

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};
CommandResult RunProgram(const std::vector<std::string>& argv, double timeout_s = 60.0);

std::string ReadFile(const std::string& path);
/// Every complete line of a JSON Lines file (a partly written last line is skipped).
std::vector<nlohmann::json> ReadJsonLines(const std::string& path);

/// Child pids from swarm_launch's "started ... (pid N" progress lines, in start order.
std::vector<pid_t> ChildPids(const std::string& launcher_output);
double NowS();  ///< monotonic clock
void SleepS(double s);

}  // namespace swarm::testing
