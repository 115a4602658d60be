// Agents that fly another scenario file: which side of a disagreement leaves.
//
// Every agent states the digest of its scenario file (AgentState::scenario_digest). An agent
// started with another file, or another version of it, would search another area with other
// peers and never finish; the swarm must tell it apart. Of the agents heard, those that state
// this agent's digest (itself included) agree with it; for a peer that states another, the
// agents stating that other digest disagree. More agents disagreeing than agreeing: this agent
// is the odd one out and leaves. As many: the side that has said less leaves (the one started
// later, as with a duplicate id: state sequence numbers rise at the same rate). Otherwise the
// peer is the odd one: its samples are rejected.
// Pure: no clock, no I/O.
#pragma once

#include <cstdint>
#include <map>

#include "swarm/types/messages.hpp"

namespace swarm::coordination {

class ScenarioAgreement {
 public:
  explicit ScenarioAgreement(std::uint64_t mine) : mine_(mine) {}

  enum class Verdict {
    kSame,   ///< the peer flies this agent's scenario
    kOther,  ///< the peer flies another: reject its samples
    kLeave,  ///< this agent is the odd one out: it must leave
  };
  /// A peer's state said it flies `digest`, at state sequence number `peer_seq`; this agent has
  /// said `my_seq` states.
  Verdict Heard(types::AgentId peer,
                std::uint64_t digest,
                std::uint32_t peer_seq,
                std::uint32_t my_seq);

  std::uint64_t mine() const { return mine_; }

 private:
  struct Peer {
    std::uint64_t digest = 0;
    std::uint32_t seq = 0;
  };
  std::uint64_t mine_;
  std::map<types::AgentId, Peer> peers_;
};

}  // namespace swarm::coordination
