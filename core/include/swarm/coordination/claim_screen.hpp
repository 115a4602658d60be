// What no honest agent says, judged across samples: the edge's memory of each agent's term.
//
// A validator sees one sample; some lies take two. An agent's term never goes back while it
// runs (it rises on every election it takes part in and is never lowered), and a leader claims
// only its current term. So, from one agent within one incarnation:
//   - a state whose term is below that agent's last state term,
//   - a leader claim (an election message of kind kLeader) whose term is below that agent's
//     last leader claim,
// is a replay or a forgery, and is rejected. Each is judged against the same topic only: one
// writer's samples arrive in order, but a state and an election message do not arrive in the
// order they were sent (a lost election message is re-sent after later states). A leader that was
// cut off and still asserts its old term to agents that moved on is not one: it never heard the new
// term, says nothing behind its own back, and the election answers it with the newer term (Raft,
// section 5.1). That stays the election's business.
//
// A restart shows as a new incarnation in the agent's state and starts its record afresh.
// Pure: no clock, no I/O.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "swarm/types/messages.hpp"

namespace swarm::coordination {

class ClaimScreen {
 public:
  /// Why a state cannot be believed, or nothing if it can (and it is then remembered).
  std::optional<std::string> Check(const types::AgentState& s);
  /// Why an election message cannot be believed, or nothing if it can.
  std::optional<std::string> Check(const types::ElectionMessage& m);

 private:
  struct Record {
    std::uint32_t incarnation = 0;
    bool has_state = false;
    std::uint32_t state_term = 0;   ///< the term of its last state
    std::uint32_t leader_term = 0;  ///< the term of its last leader claim
  };
  std::map<types::AgentId, Record> records_;
};

}  // namespace swarm::coordination
