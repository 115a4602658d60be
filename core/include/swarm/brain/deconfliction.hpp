// Vertical conflict resolution between agents: each agent looks a few seconds ahead along its
// own and its peers' reported motion and, where it would pass too close to a peer ranked
// below it, climbs above that peer. Ranks are the altitude layers (LayerRank), unique in the
// swarm, so the agent of the lowest rank never moves for anyone and each one answers only to
// ranks below its own: two agents never chase each other up. Pure: the brain feeds it the
// states it heard.
#pragma once

#include <string>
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
  bool IsValid(std::string* error) const;
};

/// A peer as last heard, moved on along its velocity to the present.
struct Traffic {
  types::AgentId id = types::kNoAgent;
  int rank = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
};

/// How far (m, >= 0) above its planned position `p_W` (moving at `v_W`) an agent of `rank` must
/// fly to keep protect_v_m above every lower-ranked peer it would pass within protect_h_m of
/// in the next horizon_s, at most max_climb_m; a peer above it now that it could not top at
/// climb_rate_m_s before the conflict begins is left alone (climbing would cross its level), as
/// is one that stays enough_v_m above it through the conflict.
/// `climbed_m`: how far above `p_W` the agent is, from the climb it has flown so far; whether
/// it is under or over a peer is judged from there.
double ClimbToClear(const Eigen::Vector3d& p_W,
                    const Eigen::Vector3d& v_W,
                    int rank,
                    const std::vector<Traffic>& traffic,
                    const DeconflictionParams& params,
                    double climbed_m = 0.0);

}  // namespace swarm::brain
