// The swarm as one agent hears it: the membership (each peer alive, suspected, lost or failed,
// and when it was last heard) and each peer's latest state that counted. Pure: fed with states
// and transport losses on protocol time, it answers who is alive, who searches, and who was
// lost only recently (a lossy link may have done it to a live one).
#pragma once

#include <map>
#include <vector>

#include "swarm/coordination/membership.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::brain {

/// A mode an able searcher is in: on the ground ready, taking off, in transit, searching, held.
bool SearchingMode(types::Mode m);

class Peers {
 public:
  /// `low_battery_soc`: below it a searcher is not able to search on.
  Peers(const coordination::MembershipParams& params, double low_battery_soc);

  /// A peer's state heard at protocol time p: kept when it counts (the membership's word:
  /// newer than the last of its incarnation). @returns whether it counted.
  bool Hear(const types::AgentState& s, double p, std::vector<coordination::MemberEvent>* events);
  /// The transport found `id` lost (its lease ran out).
  void TransportLost(types::AgentId id, double p, std::vector<coordination::MemberEvent>* events);
  /// The membership's timeouts at protocol time p.
  void Tick(double p, std::vector<coordination::MemberEvent>* events);

  /// Alive or suspected (not failed, not lost).
  bool Alive(types::AgentId id) const;
  /// A searcher whose last state says it is searching with charge to go on.
  bool Searching(types::AgentId id) const;
  /// Lost by the transport's lease (not by its own word) and silent for less than within_s at
  /// protocol time p.
  bool RecentlyLost(types::AgentId id, double p, double within_s) const;
  /// Its latest state, or nullptr if none counted yet.
  const types::AgentState* state(types::AgentId id) const;
  const std::map<types::AgentId, types::AgentState>& states() const { return states_; }
  const coordination::Membership& membership() const { return membership_; }

 private:
  coordination::Membership membership_;
  std::map<types::AgentId, types::AgentState> states_;
  double low_battery_soc_;
};

}  // namespace swarm::brain
