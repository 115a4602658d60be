// The edge's memory of each writer's terms: see claim_screen.hpp.
#include "swarm/coordination/claim_screen.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace swarm::coordination {

bool ClaimScreenParams::IsValid(std::string* error) const {
  if (term_window < 1 || term_window > types::kMaxTerm / 1024) {
    if (error)
      *error = "term_window must be in [1, " + std::to_string(types::kMaxTerm / 1024) + "]";
    return false;
  }
  return true;
}

ClaimScreen::ClaimScreen(ClaimScreenParams params) : params_(params) {
  std::string error;
  if (!params_.IsValid(&error)) throw std::invalid_argument("claim screen: " + error);
}

bool ClaimScreen::AnyState() const {
  return std::any_of(records_.begin(), records_.end(),
                     [](const auto& kv) { return kv.second.has_state; });
}

std::uint32_t ClaimScreen::ReferenceTerm() const {
  // Each agent's term is the lowest its writers state: a forger beside the genuine writer
  // cannot raise it.
  std::map<types::AgentId, std::uint32_t> lowest;
  for (const auto& [key, r] : records_) {
    if (!r.has_state) continue;
    const auto [it, added] = lowest.emplace(key.first, r.state_term);
    if (!added) it->second = std::min(it->second, r.state_term);
  }
  if (lowest.empty()) return own_term_;
  std::vector<std::uint32_t> terms;
  terms.reserve(lowest.size());
  for (const auto& [agent, term] : lowest) terms.push_back(term);
  const std::size_t mid = (terms.size() - 1) / 2;
  std::nth_element(terms.begin(), terms.begin() + static_cast<std::ptrdiff_t>(mid), terms.end());
  return std::max(own_term_, terms[mid]);
}

std::optional<std::string> ClaimScreen::OutOfReach(const char* what,
                                                   types::AgentId agent,
                                                   std::uint32_t term) const {
  const std::uint32_t reference = ReferenceTerm();
  if (term <= reference || term - reference <= params_.term_window) return std::nullopt;
  return "agent " + std::to_string(agent) + " " + what + " term " + std::to_string(term) +
         ", more than " + std::to_string(params_.term_window) + " above the swarm's term " +
         std::to_string(reference) + " (a forgery)";
}

std::optional<std::string> ClaimScreen::Check(const types::AgentState& s, const WriterId& writer) {
  // Until some agent's state is known, the first one sets the scale.
  if (AnyState()) {
    if (auto why = OutOfReach("states", s.agent_id, s.term)) return why;
  }
  Record& r = records_[{s.agent_id, writer}];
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

std::optional<std::string> ClaimScreen::Check(const types::ElectionMessage& m,
                                              const WriterId& writer) {
  if (auto why = OutOfReach("speaks in", m.sender_id, m.term)) return why;
  if (m.kind != types::ElectionKind::kLeader) return std::nullopt;
  const auto it = records_.find({m.sender_id, writer});
  const std::uint32_t last = it == records_.end() ? 0 : it->second.leader_term;
  if (m.term < last) {
    return "agent " + std::to_string(m.sender_id) + " claims to lead term " +
           std::to_string(m.term) + " after leading term " + std::to_string(last) +
           " (a stale leader claim: a replay or a forgery)";
  }
  records_[{m.sender_id, writer}].leader_term = m.term;
  return std::nullopt;
}

std::optional<std::string> ClaimScreen::Check(const types::Allocation& a) const {
  return OutOfReach("allocates in", a.issuer_id, a.term);
}

}  // namespace swarm::coordination
