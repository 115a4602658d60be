// Vertical conflict resolution between agents: each agent looks a few seconds ahead along its
// own and its peers' reported motion and, where it would pass too close to a peer ranked
// below it, climbs above that peer, or holds a climb or descent of its plan that would take it
// through that peer's level. Ranks are the altitude layers (LayerRank), unique in the swarm, so
// the agent of the lowest rank never moves for anyone and each one answers only to ranks below
// its own: two agents never chase each other up. One setting off level from a hover also waits
// for a climb or descent of any rank under (over) its way: the moment it sets off is in nobody
// else's view. Pure: the brain feeds it the states it heard.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "swarm/types/messages.hpp"

namespace swarm::brain {

struct DeconflictionParams {
  double horizon_s = 8.0;     ///< mission s looked ahead
  double protect_h_m = 8.0;   ///< a predicted horizontal miss below this is a conflict
  double protect_v_m = 10.0;  ///< the vertical separation kept in a conflict
  /// A peer that stays this far below (or above) through the conflict is left alone: agents a
  /// layer apart flying one line climbed for each other, and each climb put one into the next
  /// one's layer (two came within 1.3 m so).
  double enough_v_m = 5.0;
  double max_age_s = 6.0;     ///< a peer's state older than this (mission s) is not used
  double max_climb_m = 40.0;  ///< never more than this above the planned level
  /// The rate a give-way climb is flown at (the brain sets it to its own climb rate,
  /// BrainParams::climb_rate_m_s, whatever is given here). A peer above that could not be topped at
  /// it before the conflict begins is not climbed for: the climb would cross its level as it passes
  /// (an agent descending to land climbed back into the level of one crossing over it, 1.9 m).
  double climb_rate_m_s = 5.0;
  double aside_m = 2.0;          ///< standing aside: this much beyond protect_h_m from the peer
  double aside_speed_m_s = 2.0;  ///< and moving there (and back) at up to this speed
  bool IsValid(std::string* error) const;
};

/// Where a peer is and how fast it goes.
struct Motion {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
};

/// A peer as last heard, moved on along its velocity to the present.
struct Traffic {
  Traffic() = default;
  Traffic(types::AgentId id_,
          int rank_,
          const Eigen::Vector3d& p_W_,
          const Eigen::Vector3d& v_W_,
          std::optional<Motion> onward_ = std::nullopt,
          double onward_age_s_ = 0.0)
      : id(id_),
        rank(rank_),
        p_W(p_W_),
        v_W(v_W_),
        onward(std::move(onward_)),
        onward_age_s(onward_age_s_) {}

  types::AgentId id = types::kNoAgent;
  int rank = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  /// Where it was heard and the velocity its plan flies on at (AgentState::onward_v_W), when it
  /// said one: a hover about to set off.
  std::optional<Motion> onward;
  /// How long ago (mission s) `onward` was heard.
  double onward_age_s = 0.0;
};

/// The ways a peer may be flying now: as it flies, and when it said a way on, that way from
/// where it was heard (still held there) and from where it would be had it set off then. A
/// searcher heard setting off 3.4 s before had in fact caught up with another at 10 m/s; as seen
/// from where it was heard it was 25 m behind and the other climbed into its level (fuzz seed
/// 3198: 4.5 m).
std::vector<Motion> Ways(const Traffic& o);

/// How far (m, >= 0) above its planned position `p_W` (moving at `v_W`) an agent of `rank` must
/// fly to keep protect_v_m above every lower-ranked peer it would pass within protect_h_m of
/// in the next horizon_s, at most max_climb_m; a peer above it now that it could not top at
/// climb_rate_m_s before the conflict begins is left alone (climbing would cross its level), as
/// is one that stays enough_v_m above it through the conflict.
/// `climbed_m`: how far above `p_W` the agent is, from the climb it has flown so far; whether
/// it is under or over a peer is judged from there.
/// `blocked` (when given): set when the climb a conflict still ahead needs is more than traffic
/// staying above leaves room for (one coming down through this one's level as it crosses):
/// the plan should wait short of the conflict instead.
double ClimbToClear(const Eigen::Vector3d& p_W,
                    const Eigen::Vector3d& v_W,
                    int rank,
                    const std::vector<Traffic>& traffic,
                    const DeconflictionParams& params,
                    double climbed_m = 0.0,
                    bool* blocked = nullptr);

/// The same for an agent whose motion is known more than one way (as its plan flies and as the
/// vehicle flies, lagging behind it): the climb any of them needs, under the ceiling all of them
/// leave. A climb needed as the plan flies took a searcher into the level of one overtaking it
/// from behind, seen closing only as the vehicle flew, slower than its plan (fuzz seed 3198).
double ClimbToClear(const std::vector<Motion>& own,
                    int rank,
                    const std::vector<Traffic>& traffic,
                    const DeconflictionParams& params,
                    double climbed_m = 0.0,
                    bool* blocked = nullptr);

/// Whether a plan flying on at `onward_W` from `p_W` (`climbed_m` above it) must wait where it
/// is, for one of the peers it would pass within protect_h_m of in the next horizon_s:
///  - its climb or descent would bring it within protect_v_m of a lower-ranked peer's level, or
///    across it (lower ranks never wait for higher ones this way, so these waits never go round
///    in a circle). Searchers climbing out of a row of bases rose through the level of one
///    departing across over them: 3.4 m and 4.0 m.
///  - `from_rest`, setting off, it would pass over (under) a peer of any rank climbing
///    (descending) to within protect_v_m of its level or across it: a peer's climb shows in
///    its states, the moment a hovering one sets off does not (states come seconds apart at a
///    time scale or in a large swarm), so the one setting off is the one that sees it coming.
///    One left its hover across the way of one coming down to its commence point: 2.6 m.
///  - `from_rest`, climbing or descending, it would come within protect_v_m of the level of a
///    peer of any rank over (under) it, within protect_h_m across and holding its level: the one
///    in the way stands aside (StandAside) or flies on first.
bool HoldForTraffic(const Eigen::Vector3d& p_W,
                    const Eigen::Vector3d& onward_W,
                    int rank,
                    const std::vector<Traffic>& traffic,
                    const DeconflictionParams& params,
                    double climbed_m,
                    bool from_rest);

/// Where, across, an agent of `rank` must stand off its plan's column to let a lower-ranked peer
/// over it come down through its level (or one hovering over it stay there while its own plan
/// climbs): the offset from `p_W` (zero: none). Only for a plan climbing, descending or holding
/// in place (`onward_W` level speed under 1 m/s) and a peer hovering or moving up or down over
/// it (within protect_h_m across, all its Ways under 1 m/s across) that comes within protect_v_m
/// of its level: it can neither climb over that one nor wait it out. Away from the peer, to
/// protect_h_m + aside_m from it; straight over each other, in a direction set by `rank`.
/// A rescuer climbing out from a collection on a searcher's base waited under the searcher
/// hovering over its base, then climbed into it as it came down to land (fuzz seed 3004: 1.6 m).
Eigen::Vector2d StandAside(const Eigen::Vector3d& p_W,
                           const Eigen::Vector3d& onward_W,
                           int rank,
                           const std::vector<Traffic>& traffic,
                           const DeconflictionParams& params,
                           double climbed_m);

}  // namespace swarm::brain
