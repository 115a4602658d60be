// swarm_launch's options: one host's mission, or (--hosts) a mission placed across hosts.
#pragma once

#include <string>
#include <vector>

#include "swarm/app/process.hpp"

namespace swarm::launch {

struct Options {
  std::string scenario;
  int agents = 0;
  std::string run_dir;
  std::string until = "mission-complete";
  double timeout_s = 0.0;  // 0: the scenario's maximum duration at its time scale, plus a margin
  double start_delay_s = 2.0;
  int stagger_ms = -1;  // -1: 0 up to comms.full_rate_agents agents, 300 ms above
  double time_scale = 0.0;
  bool accept_faults = false;
  bool console = false;
  std::string bin_dir;
  bool print_commands = false;
  swarm::app::DdsOptions dds;
  // Across hosts (--hosts): where each process runs, how they discover one another, and, on
  // a laboratory network, what happens to the links.
  std::string hosts;
  std::string discovery = "multicast";
  std::string write_scripts;
  bool netns = false;
  std::vector<std::string> link_down;  // HOST:AT_S:FOR_S, mission seconds
};

}  // namespace swarm::launch
