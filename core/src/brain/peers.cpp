// The swarm as one agent hears it: see peers.hpp.
#include "swarm/brain/peers.hpp"

namespace swarm::brain {

using types::AgentId;
using types::Mode;

bool SearchingMode(Mode m) {
  return m == Mode::kIdle || m == Mode::kTakeoff || m == Mode::kTransit || m == Mode::kSearch ||
         m == Mode::kHold;
}

Peers::Peers(const coordination::MembershipParams& params, double low_battery_soc)
    : membership_(params), low_battery_soc_(low_battery_soc) {}

bool Peers::Hear(const types::AgentState& s,
                 double p,
                 std::vector<coordination::MemberEvent>* events) {
  if (!membership_.OnHeard(s.agent_id, s.incarnation, s.seq, s.mode == Mode::kFailed, p, events)) {
    return false;
  }
  states_[s.agent_id] = s;
  return true;
}

void Peers::TransportLost(AgentId id, double p, std::vector<coordination::MemberEvent>* events) {
  membership_.OnTransportLost(id, p, events);
}

void Peers::Tick(double p, std::vector<coordination::MemberEvent>* events) {
  membership_.Tick(p, events);
}

bool Peers::Alive(AgentId id) const {
  const auto it = membership_.members().find(id);
  if (it == membership_.members().end()) return false;
  return it->second.status == coordination::MemberStatus::kAlive ||
         it->second.status == coordination::MemberStatus::kSuspected;
}

bool Peers::Searching(AgentId id) const {
  const auto it = states_.find(id);
  return it != states_.end() && it->second.role == types::Role::kSearch &&
         SearchingMode(it->second.mode) && it->second.battery_soc >= low_battery_soc_;
}

bool Peers::RecentlyLost(AgentId id, double p, double within_s) const {
  const auto it = membership_.members().find(id);
  return it != membership_.members().end() &&
         it->second.status == coordination::MemberStatus::kLost &&
         p - it->second.last_heard_s < within_s;
}

const types::AgentState* Peers::state(AgentId id) const {
  const auto it = states_.find(id);
  return it == states_.end() ? nullptr : &it->second;
}

}  // namespace swarm::brain
