// Lockstep simulation of the election.
#include "swarm/coordination/election_swarm.hpp"

namespace swarm::coordination {

ElectionSwarm::ElectionSwarm(int n,
                             const ElectionParams& election,
                             const SimNetworkParams& network,
                             std::uint64_t seed)
    : network_(network, seed) {
  for (int i = 1; i <= n; ++i) ids_.push_back(static_cast<types::AgentId>(i));
  for (types::AgentId id : ids_) {
    agents_.push_back(std::make_unique<Election>(id, ids_, election, seed + id));
    agents_.back()->Start(0.0);
  }
}

void ElectionSwarm::Step(double dt) {
  now_ += dt;
  std::vector<std::pair<types::AgentId, types::ElectionMessage>> outgoing;
  std::vector<types::ElectionMessage> out;
  for (const auto& [to, m] : network_.Deliver(now_)) {
    out.clear();
    agents_[to - 1]->OnMessage(m, now_, &out);
    for (const auto& o : out) outgoing.emplace_back(to, o);
  }
  for (types::AgentId id : ids_) {
    if (!Alive(id)) continue;
    out.clear();
    agents_[id - 1]->Tick(now_, &out);
    for (const auto& o : out) outgoing.emplace_back(id, o);
  }
  for (const auto& [from, m] : outgoing) network_.Send(from, m, ids_, now_);
  for (types::AgentId id : ids_) {
    const Election& e = *agents_[id - 1];
    if (Alive(id) && e.role() == ElectionRole::kLeader) leaders_by_term_[e.term()].insert(id);
  }
}

void ElectionSwarm::Crash(types::AgentId id) {
  network_.Crash(id);
  agents_[id - 1]->Leave();
}

void ElectionSwarm::AnnounceFailure(types::AgentId id) {
  Crash(id);
  std::vector<types::ElectionMessage> out;
  for (types::AgentId other : ids_) {
    if (!Alive(other)) continue;
    out.clear();
    agents_[other - 1]->OnAnnouncedFailure(id, now_, &out);
    for (const auto& o : out) network_.Send(other, o, ids_, now_);
  }
}

types::AgentId ElectionSwarm::AgreedLeader(const std::vector<types::AgentId>& group) const {
  types::AgentId leader = types::kNoAgent;
  std::uint32_t term = 0;
  for (types::AgentId id : group) {
    if (!Alive(id)) continue;
    const Election& e = *agents_[id - 1];
    if (e.leader() == types::kNoAgent) return types::kNoAgent;
    if (leader == types::kNoAgent) {
      leader = e.leader();
      term = e.term();
    } else if (e.leader() != leader || e.term() != term) {
      return types::kNoAgent;
    }
  }
  bool in_group = false;
  for (types::AgentId id : group) in_group |= id == leader && Alive(id);
  return in_group ? leader : types::kNoAgent;
}

}  // namespace swarm::coordination
