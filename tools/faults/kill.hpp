// swarm_faults inject --kind kill: the agent process of an id, found on this host by its
// command line (swarm_agent --id N on the scenario and DDS domain given), killed by a signal:
// the failure no fault on swarm/fault can give, the one the agent never announces.
#pragma once

#include <string>
#include <vector>

namespace swarm::faults {

struct AgentProcess {
  int pid = 0;
  std::string command;  ///< its command line, for the operator
};

/// Agent processes on this host for agent `id` flying `scenario_path` (compared as canonical
/// paths) on DDS domain `domain` (an agent given no --domain flies the default, 42).
std::vector<AgentProcess> FindAgentProcesses(int id, const std::string& scenario_path, int domain);

/// Sends `signal` to the one agent process found. Exit 0: sent; 1: none found or the signal
/// failed; 2: more than one matches (it says which).
int KillAgent(int id, const std::string& scenario_path, int domain, int signal);

}  // namespace swarm::faults
