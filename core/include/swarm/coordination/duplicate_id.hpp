// Two processes that claim one agent id: which of them keeps it.
//
// An agent hears its own id in a state of another incarnation: another process was started
// with the same --id (an operator's slip, a launcher run twice). DDS does not notice (it
// moves one of them to another participant's ports), so the agents must. The rule needs no
// clock and holds at any moment of a mission, not only at start-up: the one that has said less
// leaves. State sequence numbers rise at the same rate in every agent of a mission, so the
// lower one started later: the newcomer, on the ground or just off it (an agent started
// without --wait-start takes off before discovery can tell it of the other). Equal sequence
// numbers (two started together): the lower incarnation leaves. So of two duplicates exactly
// one leaves, and it is never the one that was there first.
// Pure: no clock, no I/O.
#pragma once

#include <cstdint>

namespace swarm::coordination {

/// What one process claiming the id has said of itself.
struct IdClaim {
  std::uint32_t seq = 0;          ///< its last state's sequence number
  std::uint32_t incarnation = 0;  ///< random per process start
};

enum class DuplicateVerdict {
  kKeep,   ///< this process keeps the id (and reports the other)
  kLeave,  ///< this process is the duplicate: it must leave
};

DuplicateVerdict JudgeDuplicate(const IdClaim& mine, const IdClaim& theirs);

}  // namespace swarm::coordination
