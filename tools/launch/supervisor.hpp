// Starts, watches and stops child processes so that none outlives the launcher.
//
// Children run in one process group of their own (so a terminal's Ctrl-C reaches only the
// launcher, which then stops them in order) and get SIGTERM from the kernel if the launcher
// dies (PR_SET_PDEATHSIG), so a killed launcher leaves no orphans.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace swarm::launch {

struct ChildSpec {
  std::string name;               ///< e.g. "agent 3"
  std::vector<std::string> argv;  ///< argv[0] is the program path
  std::string log_path;           ///< stdout and stderr go here; empty: inherit the launcher's
};

struct ChildStatus {
  std::string name;
  pid_t pid = -1;
  bool running = false;
  int exit_code = -1;   ///< when it exited normally
  int term_signal = 0;  ///< when a signal ended it
  bool stop_requested = false;
  std::string Describe() const;
  /// Exited 0, or ended by the SIGTERM we sent.
  bool Clean() const;
};

class Supervisor {
 public:
  Supervisor() = default;
  ~Supervisor();  ///< SIGKILLs and reaps whatever still runs
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  /// Starts a child; false with *error if it could not be executed.
  bool Spawn(const ChildSpec& spec, std::string* error);
  /// Collects children that exited, without blocking; returns their indices.
  std::vector<std::size_t> Reap();
  /// SIGTERM to every running child, then SIGKILL to those still running after grace_s.
  void StopAll(double grace_s);
  /// Sends SIGTERM to one child.
  void Stop(std::size_t index);

  const std::vector<ChildStatus>& children() const { return children_; }

 private:
  pid_t group_ = 0;
  std::vector<ChildStatus> children_;
};

}  // namespace swarm::launch
