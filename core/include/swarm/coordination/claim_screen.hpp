// What no honest agent says, judged across samples: the edge's memory of each writer's terms.
//
// A validator sees one sample; some lies take two. Two rules, applied to states, election
// messages and allocations before the brain sees them:
//
// 1. Terms do not go back. An agent's term never goes back while it runs (it rises on every
//    election it takes part in and is never lowered), and a leader claims only its current
//    term. So, from one writer within one incarnation:
//      - a state whose term is below that writer's last state term,
//      - a leader claim (an election message of kind kLeader) whose term is below that
//        writer's last leader claim,
//    is a replay or a forgery, and is rejected. The record is kept per writer (the DDS writer
//    GUID) and per agent id together: a forger that copies an agent's id and incarnation writes
//    from another GUID, so its samples move its own record, never the genuine writer's. Each is
//    judged against the same topic only: one writer's samples arrive in order, but a state and
//    an election message do not arrive in the order they were sent. A leader that was cut off
//    and still asserts its old term to agents that moved on is not one: it never heard the new
//    term, says nothing behind its own back, and the election answers it with the newer term
//    (Raft, section 5.1). That stays the election's business.
//
// 2. Terms do not jump. With pre-vote, an honest swarm moves one term per election actually
//    held, and a member that lagged catches up to what the others already say. So a term more
//    than `term_window` above the swarm's reference term is a forgery: the reference is the
//    larger of this process' own term and the lower median of the other agents' state terms
//    (the lowest term among each agent's writers). One insider cannot move the median, so it
//    can push the swarm's term at most `term_window` per round of states, and the bound
//    types::kMaxTerm (which validation never accepts) is decades of such pushing away. Until
//    any agent's state is known the first state sets the scale (a process that starts late
//    must learn the swarm's term from somewhere).
//
// A rejected sample never changes a record. A restart shows as a new incarnation in the agent's
// state and starts its record afresh.
// Pure: no clock, no I/O.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "swarm/types/messages.hpp"

namespace swarm::coordination {

/// The writer a sample came from (its 16-byte DDS GUID, or any stable 16-byte identity).
using WriterId = std::array<std::uint8_t, 16>;

struct ClaimScreenParams {
  /// How far above the swarm's reference term a sample's term may be.
  std::uint32_t term_window = 16;
  bool IsValid(std::string* error) const;
};

class ClaimScreen {
 public:
  /// @throws std::invalid_argument if params are invalid.
  explicit ClaimScreen(ClaimScreenParams params = {});

  /// This process' own current term (an agent's election term; 0 for a ground station).
  void SetOwnTerm(std::uint32_t term) { own_term_ = term; }

  /// Why a state cannot be believed, or nothing if it can (and it is then remembered).
  std::optional<std::string> Check(const types::AgentState& s, const WriterId& writer);
  /// Why an election message cannot be believed, or nothing if it can.
  std::optional<std::string> Check(const types::ElectionMessage& m, const WriterId& writer);
  /// Why an allocation cannot be believed (a term out of reach), or nothing.
  std::optional<std::string> Check(const types::Allocation& a) const;

  /// The term samples are judged against: max(own term, lower median of others' states).
  std::uint32_t ReferenceTerm() const;

 private:
  struct Record {
    std::uint32_t incarnation = 0;
    bool has_state = false;
    std::uint32_t state_term = 0;   ///< the term of its last state
    std::uint32_t leader_term = 0;  ///< the term of its last leader claim
  };
  using Key = std::pair<types::AgentId, WriterId>;

  std::optional<std::string> OutOfReach(const char* what,
                                        types::AgentId agent,
                                        std::uint32_t term) const;
  bool AnyState() const;

  ClaimScreenParams params_;
  std::uint32_t own_term_ = 0;
  std::map<Key, Record> records_;
};

}  // namespace swarm::coordination
