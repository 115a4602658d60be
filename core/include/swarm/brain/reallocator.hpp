// The re-allocation of the uncovered area (algorithm 6.1) and the clocks it runs by. The
// leader hands out cells whose owner is no longer available (orphans) once they have been
// orphaned for orphan_persistence_s, at once when every owner has been silent or unavailable
// that long, and re-issues an inherited allocation under its own term; with nothing orphaned,
// it shares the busiest searcher's cells with those idle that long (where enabled); a leader
// that hears no quorum hands out nothing. Without a leader for leaderless_takeover_s, a searcher
// computes the allocation the leader would issue and flies its own share of it. Pure: given the
// swarm as the brain sees it, it says which allocation to issue or to fly.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "swarm/coordination/allocation.hpp"
#include "swarm/coordination/membership.hpp"
#include "swarm/planning/coverage.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::brain {

struct ReallocationParams {
  double orphan_persistence_s = 0.3;   ///< orphans wait this long (protocol s)
  double startup_grace_s = 1.0;        ///< before, an agent never heard may still be starting
  double leaderless_takeover_s = 5.0;  ///< no leader this long: searchers take over
  /// With no orphans, a searcher idle for the orphan persistence takes a share of the busiest
  /// one's cells, each share at least this many cells (coordination::Rebalance; 0: never).
  int rebalance_min_cells = 0;
  /// How searchers sweep, which sets how far a helper may be taken from (RebalanceParams).
  std::optional<planning::CellSweepParams> rebalance_sweep;
  bool IsValid(std::string* error) const;
};

/// The swarm as the brain sees it at one tick, for one re-allocation step.
struct SwarmView {
  const types::Allocation* allocation = nullptr;       ///< the allocation held
  const std::vector<types::AgentId>* owner = nullptr;  ///< each cell's owner under it
  const planning::CoverageGrid* grid = nullptr;        ///< the merged coverage
  const std::map<types::AgentId, coordination::MemberInfo>* members = nullptr;
  /// The searchers that can take area (alive, searching, charge to go on), scenario order.
  std::vector<coordination::SearcherStatus> searchers;
  /// Those, and the searchers only the transport found lost, recently and while searching:
  /// whose cells are not orphans yet.
  std::vector<types::AgentId> keeping;
  bool everyone_heard = true;   ///< every agent of the scenario heard at least once
  std::size_t heard_alive = 1;  ///< members alive, itself included
  std::size_t quorum = 1;       ///< the election's
  bool peers_disagree = false;  ///< an alive peer holds another allocation version
  types::AgentId self = types::kNoAgent;
  std::uint32_t term = 0;  ///< the election's current term
  double range_m = 0.0;    ///< the radio range, for the shares' contiguity
  double t = 0.0;          ///< mission time
  double p = 0.0;          ///< protocol time
};

class Reallocator {
 public:
  /// @throws std::invalid_argument if params are invalid.
  explicit Reallocator(ReallocationParams params);

  /// Every agent, every tick: the searchers of `all` not in `available` are unavailable from
  /// now on (unless already), the others no more; and whether the swarm has a leader. A new
  /// leader then knows how long cells have been orphaned.
  void Track(const std::vector<types::AgentId>& all,
             const std::set<types::AgentId>& available,
             bool leaderless,
             double p);
  /// The leader, once settled: the next allocation when one is due, else nothing.
  std::optional<types::Allocation> LeaderStep(const SwarmView& v);
  /// Whether the last allocation LeaderStep gave shares a busy searcher's cells (nothing was
  /// orphaned), rather than re-allocating orphans.
  bool shared_work() const { return shared_work_; }
  /// No leader for leaderless_takeover_s at protocol time p.
  bool TakeoverDue(double p) const;
  /// How long the swarm has been without a leader at protocol time p (0 with one).
  double leaderless_for_s(double p) const;
  /// Without a leader: the allocation the leader would issue now, when some cell is orphaned
  /// (to fly, not to publish).
  std::optional<types::Allocation> Takeover(const SwarmView& v) const;

 private:
  /// Every owner of these cells silent, or unavailable, for the orphan persistence.
  bool OwnersLongGone(const SwarmView& v, const std::vector<int>& cells) const;
  /// A leader of a newer term than its allocation's re-issues it (followers may hold another).
  static bool Inherited(const SwarmView& v);
  static types::Allocation Next(const SwarmView& v);
  /// The busiest searcher's cells shared with the idle ones, once they have been idle for the
  /// orphan persistence.
  std::optional<types::Allocation> ShareWork(const SwarmView& v);

  ReallocationParams params_;
  std::map<types::AgentId, double> unavailable_since_p_;
  std::optional<double> orphans_since_p_;
  std::optional<double> idle_since_p_;  // a share of the busiest one's cells due since
  bool shared_work_ = false;
  std::optional<double> leaderless_since_p_;
};

}  // namespace swarm::brain
