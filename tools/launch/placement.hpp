// Where each process of a mission runs: a placement file names the hosts, their LAN addresses,
// and what each runs (agents, the ground station, a discovery server). The launcher turns it
// into the exact command of every process on every host, or runs it all on a laboratory
// network of namespaces.
//
//   hosts:
//     - {name: ground, address: 192.168.10.1, ground_station: true, discovery_server: 0}
//     - {name: alpha, address: 192.168.10.11, agents: [1, 2, 3], discovery_server: 1}
//     - {name: bravo, address: 192.168.10.12, agents: [4, 5, 6], clock_offset_ms: 300}
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "swarm/mission/scenario.hpp"

namespace swarm::launch {

struct HostPlacement {
  std::string name;
  std::string address;  ///< IPv4 on the LAN (the lab gives its own with --netns)
  std::vector<int> agents;
  bool ground_station = false;
  std::optional<int> discovery_server;  ///< this host runs the server of that id (0: primary)
  double clock_offset_ms = 0.0;         ///< this host's clock is that far ahead (tests)
};

struct Placement {
  std::string path;
  std::vector<HostPlacement> hosts;
  const HostPlacement* GroundStation() const;
  /// Discovery servers' hosts in id order (0, 1, ...).
  std::vector<const HostPlacement*> DiscoveryServers() const;
};

/// The port discovery server `id` listens on.
inline int DiscoveryServerPort(int id) { return 11811 + id; }

/// Loads and checks a placement against the scenario: every agent placed exactly once, one
/// ground station, distinct names and addresses, discovery server ids 0..n-1.
/// @throws mission::ScenarioError with one "FILE:LINE: FIELD: reason (got VALUE)" per problem.
Placement LoadPlacement(const std::string& path, const mission::Scenario& scenario);
Placement ParsePlacement(const std::string& text,
                         const std::string& path,
                         const mission::Scenario& scenario);

}  // namespace swarm::launch
