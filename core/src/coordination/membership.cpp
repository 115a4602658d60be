// Membership and failure detection: heartbeat silence thresholds and sequence checks.
#include "swarm/coordination/membership.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::coordination {

bool MembershipParams::IsValid(std::string* error) const {
  if (!(suspect_after_s > 0.0 && std::isfinite(suspect_after_s))) {
    if (error) *error = "suspect_after_s must be positive";
    return false;
  }
  if (!(lost_after_s > suspect_after_s && std::isfinite(lost_after_s))) {
    if (error) *error = "lost_after_s must be greater than suspect_after_s";
    return false;
  }
  if (rejoin_after_samples < 1) {
    if (error) *error = "rejoin_after_samples must be at least 1";
    return false;
  }
  return true;
}

const char* ToString(MemberStatus status) {
  switch (status) {
    case MemberStatus::kAlive:
      return "alive";
    case MemberStatus::kSuspected:
      return "suspected";
    case MemberStatus::kLost:
      return "lost";
    case MemberStatus::kFailed:
      return "failed";
  }
  return "?";
}

const char* ToString(MemberEvent::Kind kind) {
  switch (kind) {
    case MemberEvent::Kind::kJoined:
      return "joined";
    case MemberEvent::Kind::kRecovered:
      return "recovered";
    case MemberEvent::Kind::kRejoined:
      return "rejoined";
    case MemberEvent::Kind::kRestarted:
      return "restarted";
    case MemberEvent::Kind::kSuspected:
      return "suspected";
    case MemberEvent::Kind::kLost:
      return "lost";
    case MemberEvent::Kind::kFailed:
      return "failed";
  }
  return "?";
}

Membership::Membership(const MembershipParams& params) : params_(params) {
  std::string error;
  if (!params_.IsValid(&error)) throw std::invalid_argument("membership: " + error);
}

bool Membership::OnHeard(types::AgentId id,
                         std::uint32_t incarnation,
                         std::uint32_t seq,
                         bool announced_failed,
                         double now_s,
                         std::vector<MemberEvent>* events) {
  using Kind = MemberEvent::Kind;
  auto it = members_.find(id);
  if (it == members_.end()) {
    MemberInfo m;
    m.id = id;
    m.incarnation = incarnation;
    m.last_seq = seq;
    m.first_heard_s = m.last_heard_s = now_s;
    m.samples = 1;
    m.status = announced_failed ? MemberStatus::kFailed : MemberStatus::kAlive;
    members_.emplace(id, m);
    events->push_back({Kind::kJoined, id, now_s});
    if (announced_failed) events->push_back({Kind::kFailed, id, now_s});
    return true;
  }
  MemberInfo& m = it->second;
  const bool restarted = incarnation != m.incarnation;
  if (!restarted && seq <= m.last_seq) {
    ++m.stale;
    return false;
  }
  if (!restarted) m.missed += seq - m.last_seq - 1;
  m.incarnation = incarnation;
  m.last_seq = seq;
  m.last_heard_s = now_s;
  ++m.samples;
  if (announced_failed) {
    if (m.status != MemberStatus::kFailed) events->push_back({Kind::kFailed, id, now_s});
    m.status = MemberStatus::kFailed;
    return true;
  }
  if (restarted) {
    m.status = MemberStatus::kAlive;
    m.fresh_since_lost = 0;
    events->push_back({Kind::kRestarted, id, now_s});
    return true;
  }
  switch (m.status) {
    case MemberStatus::kAlive:
      break;
    case MemberStatus::kSuspected:
      m.status = MemberStatus::kAlive;
      events->push_back({Kind::kRecovered, id, now_s});
      break;
    case MemberStatus::kLost:
    case MemberStatus::kFailed:
      // A failed agent that keeps sending without the failure flag has recovered; treat it like
      // a lost one coming back so a single stray sample does not revive it.
      if (++m.fresh_since_lost >= params_.rejoin_after_samples) {
        m.status = MemberStatus::kAlive;
        m.fresh_since_lost = 0;
        events->push_back({Kind::kRejoined, id, now_s});
      }
      break;
  }
  return true;
}

void Membership::OnTransportLost(types::AgentId id,
                                 double now_s,
                                 std::vector<MemberEvent>* events) {
  auto it = members_.find(id);
  if (it == members_.end()) return;
  MemberInfo& m = it->second;
  if (m.status == MemberStatus::kAlive || m.status == MemberStatus::kSuspected) {
    m.status = MemberStatus::kLost;
    m.fresh_since_lost = 0;
    events->push_back({MemberEvent::Kind::kLost, id, now_s});
  }
}

void Membership::Tick(double now_s, std::vector<MemberEvent>* events) {
  for (auto& [id, m] : members_) {
    const double silent_s = now_s - m.last_heard_s;
    if (m.status == MemberStatus::kAlive && silent_s >= params_.suspect_after_s) {
      m.status = MemberStatus::kSuspected;
      events->push_back({MemberEvent::Kind::kSuspected, id, now_s});
    }
    if (m.status == MemberStatus::kSuspected && silent_s >= params_.lost_after_s) {
      m.status = MemberStatus::kLost;
      m.fresh_since_lost = 0;
      events->push_back({MemberEvent::Kind::kLost, id, now_s});
    }
  }
}

std::size_t Membership::CountActive() const {
  std::size_t n = 0;
  for (const auto& [id, m] : members_) {
    if (m.status == MemberStatus::kAlive || m.status == MemberStatus::kSuspected) ++n;
  }
  return n;
}

bool Membership::LossesSettled(double now_s) const {
  return std::all_of(members_.begin(), members_.end(), [&](const auto& kv) {
    const MemberInfo& m = kv.second;
    return m.status != MemberStatus::kLost || now_s - m.last_heard_s >= params_.lost_after_s;
  });
}

}  // namespace swarm::coordination
