// Deterministic simulation of the election over a simulated network: N agents stepped in
// lockstep, for property tests over thousands of seeded schedules and for failover figures.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <vector>

#include "swarm/coordination/election.hpp"
#include "swarm/coordination/sim_network.hpp"

namespace swarm::coordination {

class ElectionSwarm {
 public:
  /// Agents 1..n, all starting at time 0.
  ElectionSwarm(int n,
                const ElectionParams& election,
                const SimNetworkParams& network,
                std::uint64_t seed);

  /// Advances time by dt: delivers due messages, ticks every live agent, sends what they say.
  void Step(double dt);
  /// Kills an agent silently (SIGKILL): it stops, nobody is told.
  void Crash(types::AgentId id);
  /// An agent announces its failure and lands: everyone removes it from the electorate.
  void AnnounceFailure(types::AgentId id);

  SimNetwork<types::ElectionMessage>& network() { return network_; }
  const Election& agent(types::AgentId id) const { return *agents_.at(id - 1); }
  double now() const { return now_; }
  bool Alive(types::AgentId id) const { return !network_.Crashed(id); }
  std::vector<types::AgentId> ids() const { return ids_; }

  /// Every (term, leader) any agent ever took up: the safety check.
  const std::map<std::uint32_t, std::set<types::AgentId>>& leaders_by_term() const {
    return leaders_by_term_;
  }
  /// The leader every live agent of `group` knows, in one term, if they all agree and it is
  /// one of them; 0 otherwise.
  types::AgentId AgreedLeader(const std::vector<types::AgentId>& group) const;

 private:
  std::vector<types::AgentId> ids_;
  std::vector<std::unique_ptr<Election>> agents_;
  SimNetwork<types::ElectionMessage> network_;
  std::map<std::uint32_t, std::set<types::AgentId>> leaders_by_term_;
  double now_ = 0.0;
};

}  // namespace swarm::coordination
