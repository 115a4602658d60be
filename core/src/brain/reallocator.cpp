// The re-allocation of the uncovered area and its clocks: see reallocator.hpp.
#include "swarm/brain/reallocator.hpp"

#include <cmath>
#include <stdexcept>

namespace swarm::brain {

using types::AgentId;

namespace {

bool SweepValid(const std::optional<planning::CellSweepParams>& sweep, std::string* error) {
  std::string why;
  if (!sweep || sweep->IsValid(&why)) return true;
  if (error) *error = "rebalance_sweep: " + why;
  return false;
}

}  // namespace

bool ReallocationParams::IsValid(std::string* error) const {
  auto check = [&](const char* field, double v, bool ok, const char* must) {
    if (ok && std::isfinite(v)) return true;
    if (error)
      *error = std::string(field) + " must be " + must + " (got " + std::to_string(v) + ")";
    return false;
  };
  return check("orphan_persistence_s", orphan_persistence_s, orphan_persistence_s >= 0.0,
               "non-negative") &&
         check("startup_grace_s", startup_grace_s, startup_grace_s >= 0.0, "non-negative") &&
         check("leaderless_takeover_s", leaderless_takeover_s, leaderless_takeover_s > 0.0,
               "positive") &&
         check("rebalance_min_cells", rebalance_min_cells, rebalance_min_cells >= 0,
               "non-negative") &&
         SweepValid(rebalance_sweep, error);
}

Reallocator::Reallocator(ReallocationParams params) : params_(params) {
  std::string error;
  if (!params_.IsValid(&error)) throw std::invalid_argument("reallocator: " + error);
}

void Reallocator::Track(const std::vector<AgentId>& all,
                        const std::set<AgentId>& available,
                        bool leaderless,
                        double p) {
  for (AgentId id : all) {
    if (available.count(id)) {
      unavailable_since_p_.erase(id);
    } else {
      unavailable_since_p_.emplace(id, p);
    }
  }
  if (!leaderless) {
    leaderless_since_p_.reset();
  } else if (!leaderless_since_p_) {
    leaderless_since_p_ = p;
  }
}

bool Reallocator::TakeoverDue(double p) const {
  return leaderless_since_p_ && p - *leaderless_since_p_ >= params_.leaderless_takeover_s;
}

double Reallocator::leaderless_for_s(double p) const {
  return leaderless_since_p_ ? p - *leaderless_since_p_ : 0.0;
}

bool Reallocator::OwnersLongGone(const SwarmView& v, const std::vector<int>& cells) const {
  std::set<AgentId> owners;
  for (int cell : cells) owners.insert((*v.owner)[static_cast<size_t>(cell)]);
  for (AgentId o : owners) {
    const auto it = v.members->find(o);
    const auto since = unavailable_since_p_.find(o);
    const bool silent =
        it != v.members->end() && v.p - it->second.last_heard_s >= params_.orphan_persistence_s;
    const bool gone_long =
        since != unavailable_since_p_.end() && v.p - since->second >= params_.orphan_persistence_s;
    if (!silent && !gone_long) return false;
  }
  return true;
}

// Followers may hold a newer allocation than the leader's, one it never received (it was cut
// off when it was issued): only one of the leader's term puts everyone on the same allocation
// again. Not when everyone still holds the plan every agent computed alike (version 0).
bool Reallocator::Inherited(const SwarmView& v) {
  if (v.allocation->term >= v.term) return false;
  return v.allocation->version > 0 || v.peers_disagree;
}

types::Allocation Reallocator::Next(const SwarmView& v) {
  return coordination::Reallocate(*v.allocation, *v.grid, v.searchers, v.range_m, v.self, v.term,
                                  v.allocation->version + 1, v.t);
}

std::optional<types::Allocation> Reallocator::LeaderStep(const SwarmView& v) {
  if (v.p < params_.startup_grace_s && !v.everyone_heard) return std::nullopt;
  // A leader that no longer hears a quorum (cut off or muted, not yet stepped down by
  // check-quorum) may be the deposed one: it hands out nothing. The last searchers of a swarm
  // without a quorum take over without a leader (Takeover).
  if (v.heard_alive < v.quorum) {
    orphans_since_p_.reset();
    return std::nullopt;
  }
  if (v.searchers.empty()) return std::nullopt;
  const bool inherited = Inherited(v);
  const std::vector<int> orphans = coordination::OrphanCells(*v.owner, *v.grid, v.keeping);
  if (orphans.empty() && !inherited) {
    orphans_since_p_.reset();
    return ShareWork(v);
  }
  idle_since_p_.reset();
  // Orphans must persist a moment: coverage from their owner may still be in flight. Nothing
  // is in flight from an owner unavailable, or silent, for that long (a lost one was silent for
  // the liveliness lease before it was found lost), so its cells go at once.
  if (!orphans_since_p_) orphans_since_p_ = v.p;
  const bool ripe = inherited || v.p - *orphans_since_p_ >= params_.orphan_persistence_s ||
                    OwnersLongGone(v, orphans);
  if (!ripe) return std::nullopt;
  orphans_since_p_.reset();
  shared_work_ = false;
  return Next(v);
}

std::optional<types::Allocation> Reallocator::ShareWork(const SwarmView& v) {
  if (params_.rebalance_min_cells <= 0) return std::nullopt;
  const coordination::RebalanceParams share{params_.rebalance_min_cells, params_.rebalance_sweep};
  auto next = coordination::Rebalance(*v.allocation, *v.owner, *v.grid, v.searchers, share, v.self,
                                      v.term, v.allocation->version + 1, v.t);
  if (!next) {
    idle_since_p_.reset();
    return std::nullopt;
  }
  // Idle a moment first: the coverage that says a searcher is done may still be in flight
  // from the one it would help, and a searcher just done may be given more by then.
  if (!idle_since_p_) idle_since_p_ = v.p;
  if (v.p - *idle_since_p_ < params_.orphan_persistence_s) return std::nullopt;
  idle_since_p_.reset();
  shared_work_ = true;
  return next;
}

std::optional<types::Allocation> Reallocator::Takeover(const SwarmView& v) const {
  std::vector<AgentId> available;
  for (const auto& s : v.searchers) available.push_back(s.id);
  if (available.empty() || coordination::OrphanCells(*v.owner, *v.grid, available).empty()) {
    return std::nullopt;
  }
  return Next(v);
}

}  // namespace swarm::brain
