// What differs between the search strategies of thesis chapter 6 (distributed, squadron,
// hybrid), behind one interface the brain asks: the allocation the searchers start from, how a
// searcher leaves the ground, a track of the strategy's own for a region, the plan a leader
// issues, and the formation. Chosen once from the scenario by MakeSearchStrategy; the brain
// never asks which one it has.
#pragma once

#include <functional>
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "swarm/brain/params.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/planning/coverage.hpp"
#include "swarm/planning/geometry.hpp"
#include "swarm/planning/patterns.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::brain {

/// What a strategy is built from.
struct StrategyInputs {
  const mission::Scenario* scenario = nullptr;
  types::AgentId self = types::kNoAgent;
  const planning::CoverageGrid* grid = nullptr;
  double spacing_m = 0.0;  ///< between sweep tracks: (1 - overlap) W
  const BrainParams* params = nullptr;
};

/// How a searcher leaves the ground.
struct Departure {
  enum class Kind : std::uint8_t {
    kWait,    ///< not yet (the leader's plan is awaited)
    kToSlot,  ///< to its slot of the formation's start, at slot_W
    kSweep,   ///< to its own sweeps
  };
  Kind kind = Kind::kSweep;
  Eigen::Vector2d slot_W = Eigen::Vector2d::Zero();
};

/// The formation setpoint of one step.
struct FormationStep {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  bool over = false;  ///< the formation's sweep is over: what is left is swept alone
};
/// The level to fly from the vehicle's place to the slot's.
using SlotLevel = std::function<double(const Eigen::Vector2d& slot_W)>;

class SearchStrategy {
 public:
  virtual ~SearchStrategy() = default;
  /// The allocation the agents start from, version 0 (no assignment: the leader issues one).
  virtual types::Allocation Initial() const = 0;
  /// How this searcher leaves the ground now.
  virtual Departure Depart() const { return {}; }
  /// A track of the strategy's own for region r, flown at the search level (the hybrid's
  /// expanding square, once); empty: the brain sweeps the region's uncovered cells.
  virtual planning::Path OwnTrack(const types::Region& /*r*/) { return {}; }
  /// The plan a leader must issue now (before anyone has), if the strategy has one.
  virtual std::optional<types::Allocation> PlanToIssue() const { return std::nullopt; }
  /// An allocation adopted at mission time `a.mission_time_s`.
  virtual void Adopted(const types::Allocation& /*a*/) {}
  /// At the formation's start: the next formation step starts from the vehicle.
  virtual void AtFormationStart() {}
  /// In formation at mission time t: the slot's setpoint, brought there at bounded rates.
  virtual FormationStep Fly(double /*t*/,
                            double /*dt*/,
                            const Eigen::Vector3d& vehicle_p_W,
                            const SlotLevel& /*level*/) {
    return {vehicle_p_W, Eigen::Vector3d::Zero(), true};
  }
  /// When the formation starts sweeping (mission time), and this agent's offset across its
  /// legs: 0 for strategies without one.
  virtual double formation_start_s() const { return 0.0; }
  virtual double slot_offset_m() const { return 0.0; }
};

/// The scenario's strategy for agent `in.self` (a hybrid plan that cannot be built, with fewer
/// meeting points than searchers, falls back to distributed search).
std::unique_ptr<SearchStrategy> MakeSearchStrategy(const StrategyInputs& in);

/// Distributed search (thesis 6.3.2): each searcher sweeps its own part of the area, strips
/// transit-aware from the starts on a rectangle (so they finish together), cells by the
/// coordination's partition elsewhere; a leader re-allocates when one is lost.
class DistributedSearch : public SearchStrategy {
 public:
  explicit DistributedSearch(const StrategyInputs& in);
  types::Allocation Initial() const override { return initial_; }

 private:
  types::Allocation initial_;
};

}  // namespace swarm::brain
