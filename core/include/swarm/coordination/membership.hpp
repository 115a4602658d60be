// Swarm membership and failure detection from heartbeats, as a pure state machine.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "swarm/types/messages.hpp"

namespace swarm::coordination {

/// Silence thresholds, in the caller's time base (seconds).
struct MembershipParams {
  double suspect_after_s = 0.5;  ///< silence before a member is suspected
  double lost_after_s = 1.5;     ///< silence before a member is declared lost
  int rejoin_after_samples = 2;  ///< fresh samples needed before a lost member counts again

  bool IsValid(std::string* error) const;
};

enum class MemberStatus : std::uint8_t {
  kAlive,
  kSuspected,  ///< silent for suspect_after_s
  kLost,       ///< silent for lost_after_s, or its transport reported it gone
  kFailed,     ///< it announced its own failure
};
const char* ToString(MemberStatus status);

struct MemberEvent {
  enum class Kind : std::uint8_t {
    kJoined,     ///< first heard
    kRecovered,  ///< a suspected member was heard again
    kRejoined,   ///< a lost member was heard again, rejoin_after_samples times
    kRestarted,  ///< a new incarnation of a known member
    kSuspected,
    kLost,
    kFailed,  ///< announced its own failure
  };
  Kind kind;
  types::AgentId id;
  double time_s;
};
const char* ToString(MemberEvent::Kind kind);

struct MemberInfo {
  types::AgentId id = types::kNoAgent;
  MemberStatus status = MemberStatus::kAlive;
  std::uint32_t incarnation = 0;
  std::uint32_t last_seq = 0;
  double first_heard_s = 0.0;
  double last_heard_s = 0.0;
  std::uint64_t samples = 0;  ///< accepted samples
  std::uint64_t missed = 0;   ///< sequence numbers skipped (lost on the way)
  std::uint64_t stale = 0;    ///< duplicates and out-of-order samples, ignored
  int fresh_since_lost = 0;
};

/// Tracks who is in the swarm. Feed it every heard heartbeat and the transport's liveliness
/// reports, call Tick() periodically; each call appends the events it caused.
///
/// A sample counts only if it is newer than the last one of its incarnation (seq increases), so
/// a replayed or reordered sample never revives a lost member. A lost member must be heard
/// rejoin_after_samples times before it counts again, which damps flapping links.
class Membership {
 public:
  explicit Membership(const MembershipParams& params);

  /// @returns true if the sample was fresh (accepted), false if stale or a duplicate.
  bool OnHeard(types::AgentId id,
               std::uint32_t incarnation,
               std::uint32_t seq,
               bool announced_failed,
               double now_s,
               std::vector<MemberEvent>* events);

  /// The transport says the member's heartbeat writer is gone (e.g. DDS liveliness lost).
  void OnTransportLost(types::AgentId id, double now_s, std::vector<MemberEvent>* events);

  /// Applies the silence thresholds at time now_s.
  void Tick(double now_s, std::vector<MemberEvent>* events);

  const std::map<types::AgentId, MemberInfo>& members() const { return members_; }
  /// Members alive or suspected (not yet declared lost or failed).
  std::size_t CountActive() const;
  /// Whether every lost member has been silent for lost_after_s at now_s. A transport report
  /// (OnTransportLost) comes sooner, after a lease: a member that is only slow may still be
  /// heard again, so what waits on the losses (a mission's end) waits until they are settled.
  bool LossesSettled(double now_s) const;

 private:
  MembershipParams params_;
  std::map<types::AgentId, MemberInfo> members_;
};

}  // namespace swarm::coordination
