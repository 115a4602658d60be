// The edge's memory of each agent's term: see claim_screen.hpp.
#include "swarm/coordination/claim_screen.hpp"

namespace swarm::coordination {

std::optional<std::string> ClaimScreen::Check(const types::AgentState& s) {
  Record& r = records_[s.agent_id];
  if (!r.has_state || r.incarnation != s.incarnation) {
    // First word from this run of the agent: a restart starts with term 0 and learns again.
    r = Record{s.incarnation, true, s.term, 0};
    return std::nullopt;
  }
  if (s.term < r.state_term) {
    return "agent " + std::to_string(s.agent_id) + " states term " + std::to_string(s.term) +
           " after term " + std::to_string(r.state_term) +
           " in the same run (a replay or a forgery)";
  }
  r.state_term = s.term;
  return std::nullopt;
}

std::optional<std::string> ClaimScreen::Check(const types::ElectionMessage& m) {
  if (m.kind != types::ElectionKind::kLeader) return std::nullopt;
  Record& r = records_[m.sender_id];
  if (m.term < r.leader_term) {
    return "agent " + std::to_string(m.sender_id) + " claims to lead term " +
           std::to_string(m.term) + " after leading term " + std::to_string(r.leader_term) +
           " (a stale leader claim: a replay or a forgery)";
  }
  r.leader_term = m.term;
  return std::nullopt;
}

}  // namespace swarm::coordination
