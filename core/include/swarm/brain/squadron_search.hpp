// Squadron search (thesis 6.3.1): the searchers fly line abreast and sweep as one wide sensor
// (more of them than the area's width fills: one formation per width's worth, each over a band
// of the area). Every searcher flies its slot, offset across the legs from its formation's
// reference, which moves along the formation's path on mission time, on each leg at cruise or at
// what its slowest member makes there against the forecast wind. Decentralised, every agent
// derives the plan and its start time from the scenario and takes off at once; centralised, the
// leader issues the plan (allocation version 1) and the formation starts a fixed time after it was
// issued.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "swarm/brain/search_strategy.hpp"

namespace swarm::brain {

class SquadronSearch : public SearchStrategy {
 public:
  /// @param centralised the leader issues the plan (else every agent derives it).
  SquadronSearch(const StrategyInputs& in, bool centralised);

  types::Allocation Initial() const override;
  Departure Depart() const override;
  std::optional<types::Allocation> PlanToIssue() const override;
  void Adopted(const types::Allocation& a) override;
  void AtFormationStart() override { join_W_.reset(); }
  FormationStep Fly(double t,
                    double dt,
                    const Eigen::Vector3d& vehicle_p_W,
                    const SlotLevel& level) override;
  double formation_start_s() const override { return t0_s_; }
  double slot_offset_m() const override;

  /// The formation's reference (its centre) at mission time t, and its velocity.
  Eigen::Vector2d Reference(double t, Eigen::Vector2d* v_W) const;
  /// How long the formation's sweep lasts, from its start.
  double sweep_s() const { return reference_.back().t; }
  /// Across the legs (the direction slot offsets are measured along).
  const Eigen::Vector2d& across() const { return across_; }

 private:
  struct Sample {
    double t = 0.0;
    Eigen::Vector2d p = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero();
  };
  // The geometry: legs along the long axis, passes across it.
  struct Passes {
    int a_axis = 0, c_axis = 1, count = 1;
    double c_first = 0.0, swath_m = 0.0;
    double slot_m = 0.0;  // between slots: S, or less where that fills the width exactly
    Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
    bool c_reversed = false, a_reversed = false;  // from the high side across, along
  };
  void StartNearTheBases(const Eigen::Vector2d& bases_W, Passes* g) const;
  struct Squadron {
    std::vector<mission::AgentSpec> members;  // in slot order, once placed
    Passes g;                                 // over its band of the area
  };
  std::vector<Squadron> Squadrons(const Passes& box,
                                  std::vector<mission::AgentSpec> searchers) const;
  std::vector<std::vector<mission::AgentSpec>> Grouped(const Passes& box,
                                                       std::vector<mission::AgentSpec> searchers,
                                                       int count) const;
  void PlaceSlots(Squadron& sq);
  std::vector<Eigen::Vector2d> ReferencePoints(const Passes& g) const;
  struct Pace {
    double top_airspeed_m_s = 0.0;
    Eigen::Vector2d wind_W = Eigen::Vector2d::Zero();  // the forecast mean
  };
  Pace PaceOf(const mission::Scenario& scenario, const Squadron& sq) const;
  void TimeReference(const std::vector<Eigen::Vector2d>& pts, const Pace& pace);
  double ReadyS(const Squadron& sq, const Eigen::Vector2d& first_W) const;
  void OffCellCentres(int axis, Eigen::Vector2d* v) const;
  types::Allocation Swaths(const Squadron& sq) const;

  types::AgentId self_;
  BrainParams params_;
  double search_height_m_;
  planning::Polygon area_;
  Eigen::Vector2d grid_origin_W_;
  double cell_m_;
  double spacing_m_;
  bool centralised_;
  std::map<types::AgentId, double> slot_offset_m_;  // along across_, in its squadron
  Eigen::Vector2d across_ = Eigen::Vector2d::UnitX();
  std::vector<Sample> reference_;          // its squadron's, from the start of the sweep
  double ready_s_ = 0.0;                   // from take-off until its squadron's slots are reached
  double t0_s_ = 0.0;                      // its formation's start (mission time)
  types::Allocation plan_;                 // each slot's swath along every pass, all squadrons
  bool plan_received_ = false;             // centralised: the leader's plan is in hand
  std::optional<Eigen::Vector3d> join_W_;  // the formation setpoint, brought to the slot
};

}  // namespace swarm::brain
