// The ways one agent flies between places, fixed by its scenario: its altitude layer, the
// lattice of levels it departs and comes home on, the point it turns in at for its base, the
// search level over the terrain, and the legs of a transit, a track, a rescue and the way home.
// Pure geometry: what a way costs in charge is the brain's (EnergyReserve).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/brain/guidance.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/physics/terrain.hpp"
#include "swarm/planning/patterns.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::brain {

/// An agent's altitude layer, in layer spacings above its role's levels. Layers are unique in
/// the swarm and each role holds one band of them: the role flying lower (searchers, unless the
/// scenario's rescue height is below its search height) takes the first band, the other the
/// band after it, each in scenario order. So over level ground no two agents share a level: a
/// searcher's top layer and a rescuer's first cannot meet, as per-role ranks let them.
int LayerRank(const mission::Scenario& scenario, types::AgentId id);

struct RouteParams {
  double cruise_speed_m_s = 10.0;
  double climb_rate_m_s = 5.0;
  double descent_rate_m_s = 3.0;
  double terrain_window_m = 25.0;     ///< the search level clears the ground this near
  double terrain_step_m = 20.0;       ///< a track's legs re-sampled this often
  double transit_clearance_m = 20.0;  ///< above the terrain on transits
  double layer_spacing_m = mission::kLayerSpacingM;  ///< between altitude layers
  double delivery_height_m = 20.0;                   ///< above the terrain at a collection
  double rescue_clearance_m = 10.0;                  ///< above the terrain on a rescue flight
  double approach_m = 15.0;                          ///< the approach point beyond the bases' line
  bool IsValid(std::string* error) const;
};

class Routes {
 public:
  /// @throws std::invalid_argument if params are invalid or `self` is not in the scenario.
  Routes(const mission::Scenario& scenario, types::AgentId self, const RouteParams& params);

  /// This agent's altitude layer above its role's levels (LayerRank layer spacings).
  double layer_m() const { return layer_m_; }
  /// The levels it departs and comes home at: its layer above the search height over the
  /// highest base, then a whole stack of layers (every agent's) up at a time.
  const LevelLattice& lattice() const { return lattice_; }
  /// Where it turns in for its base.
  const Eigen::Vector2d& approach_W() const { return approach_W_; }

  /// The search level at p: the search height above the highest ground nearby, on its layer.
  double SearchLevel(const Eigen::Vector2d& p) const;
  /// The level to a formation slot from `from`: the slot's search level, clearing the way.
  double SlotLevel(const Eigen::Vector2d& from, const Eigen::Vector2d& slot) const;
  /// The flight level of a rescue from a to b: the scenario's fixed level, or (by default) the
  /// lowest on this agent's lattice a layer above the delivery height over the ground on the way.
  double RescueLevel(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  /// A transit from `from` to `to` clearing the terrain, departing on the lattice.
  std::vector<Leg> Transit(const Eigen::Vector3d& from,
                           const Eigen::Vector3d& to,
                           types::Mode mode) const;
  /// A track flown at the search level: transit to its first point, then every leg re-sampled
  /// so the reference keeps the search height above the terrain. `flown`: whether the agent
  /// has been in the air (else the transit is a take-off).
  std::vector<Leg> Track(const planning::Path& track,
                         const Eigen::Vector3d& from,
                         bool flown) const;
  /// Up to the rescue level, across, and down to the delivery height over the collection: on a
  /// glide as it approaches at a level by the terrain, where the glide clears the ground.
  std::vector<Leg> Rescue(const types::RescueTask& task,
                          const Eigen::Vector3d& from,
                          bool flown) const;
  /// The way home from `from`: straight up or down to the level, over the approach point, to
  /// the base, down.
  std::vector<Leg> Home(const Eigen::Vector3d& from) const;

 private:
  LevelLattice ComputeLattice(const mission::Scenario& scenario) const;
  Eigen::Vector2d ComputeApproachPoint(const mission::Scenario& scenario) const;
  bool GlideClears(const Eigen::Vector2d& a,
                   double level,
                   const Eigen::Vector2d& b,
                   double drop) const;

  RouteParams params_;
  mission::AgentSpec spec_;
  physics::Terrain terrain_;
  double search_height_m_;
  double rescue_height_m_;
  bool fixed_rescue_level_ = false;
  double layer_m_ = 0.0;
  LevelLattice lattice_;
  Eigen::Vector2d approach_W_ = Eigen::Vector2d::Zero();
};

}  // namespace swarm::brain
