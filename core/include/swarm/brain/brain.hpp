// One agent's brain: the facade the drivers call over its parts (flight and operator tables,
// the search strategy, routes, the detection desk, coverage publication, the reallocator, the
// rescue dispatcher and task book; docs/architecture.md). It is fed with what the agent hears
// (states, votes, allocations, coverage, detections, rescue tasks), what its camera sees and where
// its vehicle is, and the mission time; it returns the messages to send and the flight controller's
// setpoint. No DDS, threads, clocks or files: the agent process and the deterministic mission
// simulation drive the same code.
//
// Two time bases: flight and planning run on mission time t; the protocols (membership,
// election, publication periods) on protocol time t / time_scale, which is wall time since the
// epoch, so their timeouts mean the same network whatever the time scale.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "swarm/brain/coverage_publisher.hpp"
#include "swarm/brain/deconfliction.hpp"
#include "swarm/brain/detections.hpp"
#include "swarm/brain/energy.hpp"
#include "swarm/brain/flight_states.hpp"
#include "swarm/brain/guidance.hpp"
#include "swarm/brain/io.hpp"
#include "swarm/brain/operator_commands.hpp"
#include "swarm/brain/params.hpp"
#include "swarm/brain/peers.hpp"
#include "swarm/brain/reallocator.hpp"
#include "swarm/brain/rescue_dispatcher.hpp"
#include "swarm/brain/routes.hpp"
#include "swarm/brain/search_strategy.hpp"
#include "swarm/brain/sweep_bound.hpp"
#include "swarm/brain/task_book.hpp"
#include "swarm/coordination/allocation.hpp"
#include "swarm/coordination/election.hpp"
#include "swarm/coordination/membership.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/physics/terrain.hpp"
#include "swarm/planning/coverage.hpp"
#include "swarm/planning/patterns.hpp"
#include "swarm/planning/sensor.hpp"

namespace swarm::brain {

/// Lower bound on a scenario's search time: the larger of A / (N W v) plus the transit from
/// the farthest searcher start to the area, and D_far / v, D_far the distance from the place
/// of the area farthest from every searcher start less a footprint's half-diagonal; both plus
/// the climb to the search height. W is the searchers' sweep width at the search height, v
/// their cruise speed.
double SearchLowerBoundS(const mission::Scenario& scenario, const BrainParams& params = {});
/// The distance from the place of the area (sampled) farthest from its nearest start.
double FarthestFromStarts(const mission::Scenario& scenario,
                          const std::vector<Eigen::Vector2d>& starts_W);

class Brain {
 public:
  /// @throws std::invalid_argument if `self` is not in the scenario.
  Brain(const mission::Scenario& scenario,
        types::AgentId self,
        std::uint32_t incarnation,
        const BrainParams& params,
        std::uint64_t seed);

  // --- What the agent hears (t: mission time of reception).
  void OnState(const types::AgentState& s, double t, Outbox* out);
  void OnPeerLost(types::AgentId id, double t, Outbox* out);
  void OnElection(const types::ElectionMessage& m, double t, Outbox* out);
  void OnAllocation(const types::Allocation& a, double t, Outbox* out);
  void OnCoverage(const types::CoverageState& c, double t);
  void OnDetection(const types::Detection& d, double t);
  void OnDetectionAck(const types::DetectionAck& a, double t);
  void OnRescue(const types::RescueTask& r, double t, Outbox* out);

  // --- What it sees: one camera look (searchers only).
  void OnLook(const planning::Polygon& footprint_W,
              const std::vector<planning::Observation>& seen,
              const planning::DetectionRates& rates,
              double t,
              Outbox* out);

  /// At control rate: the mode logic and the setpoint.
  Command Control(const VehicleView& v, double t, double dt, Outbox* out);
  /// At protocol rate: membership, election, allocation, rescue dispatch, publications.
  void Tick(const VehicleView& v, double t, Outbox* out);

  /// Squadron search: when the formation starts sweeping (mission time), and the agent's
  /// offset across the legs (0 outside squadron search).
  double formation_start_s() const { return strategy_->formation_start_s(); }
  double slot_offset_m() const { return strategy_->slot_offset_m(); }
  /// Immediate announced failure (an emergency landing where it is), e.g. a fault that the
  /// airframe cannot fly through.
  void Fail(const std::string& why, double t, Outbox* out);

  /// An operator command (swarm/command) addressed to this agent or to everyone:
  /// - pause: hold, hovering where it is (on the ground: not taking off) until resume; a held
  ///   searcher keeps its area, and a held leader re-allocates and dispatches nothing;
  /// - return to base / land (where it is): the agent stands down, hands its area back (a
  ///   rescuer its task) and takes nothing new until re-tasked;
  /// - abort: the mission stops: everyone returns to base, nothing is re-allocated or
  ///   dispatched any more;
  /// - re-task (searchers): sweep the uncovered part of the given region now, then the
  ///   agent's own cells.
  /// Start belongs to the edge (it sets the mission clock) and is refused here.
  CommandReply OnCommand(const types::MissionCommand& c,
                         const VehicleView& v,
                         double t,
                         Outbox* out);
  /// The mission's time scale, when a start command sets it (before the mission starts).
  void SetTimeScale(double scale) {
    time_scale_ = scale;
    scenario_.time_scale = scale;
  }
  bool held() const { return Held(operator_); }
  bool aborted() const { return Aborted(operator_); }

  /// Mode, role, health, term, leader and allocation version for the state message.
  void FillState(types::AgentState* s) const;

  types::Mode mode() const;
  /// The way on its states say: the velocity its plan flies on at.
  const Eigen::Vector3d& onward_W() const { return onward_W_; }
  bool looking() const;  ///< camera on: a searcher in the air
  types::AgentId id() const { return self_; }
  types::Role role() const { return spec_.role; }
  const coordination::Election& election() const { return election_; }
  const coordination::Membership& membership() const { return peers_.membership(); }
  const types::Allocation& allocation() const { return allocation_; }
  const planning::CoverageGrid& coverage() const { return grid_; }
  /// Claims of cells no peer's reported camera could have seen (dropped; repeats counted).
  std::uint64_t implausible_coverage_claims() const { return implausible_cells_; }
  /// Distinct such cells held back now (not confirmed by a second agent or the leader).
  std::size_t implausible_coverage_held() const { return sweep_bound_.held(); }
  const std::map<std::uint64_t, types::Detection>& detections() const { return desk_.detections(); }
  const std::map<std::uint32_t, types::RescueTask>& rescue_tasks() const { return book_.tasks(); }
  bool search_complete() const { return search_complete_; }
  double ProtocolTime(double t) const { return t / time_scale_; }
  double search_height_m() const { return scenario_.search_height_m; }

 private:
  Command FlyFormation(const VehicleView& v, double t, double dt, Outbox* out);
  void Emit(
      Outbox* out, double t, types::Severity sev, const std::string& code, const std::string& text);
  void HandleMemberEvents(const std::vector<coordination::MemberEvent>& events,
                          double t,
                          Outbox* out);
  void Adopt(const types::Allocation& a, double t, Outbox* out);
  const types::AreaAssignment* MyAssignment() const;
  std::vector<int> MyUncoveredCells() const;
  std::vector<Leg> SweepCellLegs(const std::vector<int>& cells, const Eigen::Vector3d& from);
  bool PlanRegions(const std::vector<types::Region>& regions,
                   const Eigen::Vector3d& from,
                   bool append);
  bool PlanSearch(const Eigen::Vector3d& from, double t, Outbox* out);
  /// Charge a task takes from `from` with `soc_now` left: there, the delivery, and home.
  double SocForTask(const types::RescueTask& task,
                    const Eigen::Vector3d& from,
                    double soc_now) const;
  void PlanRescue(const types::RescueTask& task,
                  const Eigen::Vector3d& from,
                  double t,
                  Outbox* out);
  /// Charge it takes to fly `legs` from `from` with `soc_now` left and land (energy_).
  double SocToFly(const Eigen::Vector3d& from, const std::vector<Leg>& legs, double soc_now) const;
  /// The peers in the air as last heard, moved on along their velocities to mission time t.
  std::vector<Traffic> HeardTraffic(double t) const;
  /// What giving way to traffic asks of the plan flown to `cmd` (from `planned`, the vehicle
  /// without the layers of climb and step aside on top).
  struct GiveWay {
    double climb_m = 0.0;                               ///< over the planned level
    bool wait = false;                                  ///< hold the plan where it is
    Eigen::Vector2d aside_W = Eigen::Vector2d::Zero();  ///< off the plan's column
  };
  GiveWay DecideGiveWay(const VehicleView& v,
                        const VehicleView& planned,
                        const Command& cmd,
                        double t) const;
  /// Flies the layers of climb and step aside towards what `give` asks, on top of `cmd`.
  void FlyGiveWay(const GiveWay& give, bool steer, const VehicleView& v, double dt, Command* cmd);
  /// Whether a reporter is gone, for the reports this agent answers for.
  DetectionDesk::Gone ReporterGone() const;
  /// Goes home when the charge left is what the way home needs (or below the floor).
  void CheckEnergy(const VehicleView& v, double t, Outbox* out);
  void GoHome(const Eigen::Vector3d& from, double t, Outbox* out, const std::string& why);
  void OnPathDone(const VehicleView& v, double t, Outbox* out);
  void SearchPathDone(double t, Outbox* out);
  void RescuePathDone(double t, Outbox* out);
  /// The one place the flight state changes: along the table, or an abort (a brain bug).
  void Go(FlightEvent event);
  // Operator commands, as DecideCommand decides them: the agent's situation, standing down,
  // landing where it is, a re-task.
  CommandSituation Situation(const VehicleView& v) const;
  void StandDown(double t, Outbox* out);
  void LandHere(double t, Outbox* out);
  CommandReply Retask(const types::Region& region,
                      const Eigen::Vector2d& centroid,
                      const VehicleView& v,
                      double t,
                      Outbox* out);
  /// The one place the operator's hold changes, along OperatorTable().
  void Apply(OperatorEvent event);
  void PublishTask(types::RescueTask task, types::RescueStatus status, double t, Outbox* out);
  bool Available(types::AgentId id) const;
  bool AliveMember(types::AgentId id) const;
  bool RescuerGone(types::AgentId id, double t) const;
  Command ControlPlanned(const VehicleView& v, double t, double dt, Outbox* out);
  /// Crashed (true: motors off) or the battery critical (an emergency landing begins).
  bool CheckEmergency(const VehicleView& v, double t, Outbox* out, Command* cmd);
  // The step of each flight state.
  Command FromGround(const VehicleView& v, double t, Outbox* out);
  Command InFormation(const VehicleView& v, double t, double dt, Outbox* out);
  Command Delivering(double t, Outbox* out);
  Command OnceLanded(const VehicleView& v, double t, Outbox* out);
  Command WhenReady(const VehicleView& v, double t, Outbox* out);
  /// Landed after a flight on a fresh pack, with work it may still be given.
  bool MayFlyAgain(const VehicleView& v) const;
  /// Landed to ready: its task and battery flags cleared, `fresh_pack` said.
  void ReadyAgain(const VehicleView& v, double t, Outbox* out);
  /// A searcher alive that a fresh pack at the base may bring back (Scenario::battery_swap_s).
  bool SearcherMayComeBack() const;
  void LeaderDuties(const VehicleView& v, double t, Outbox* out);
  // The steps of Tick.
  void TickElection(const VehicleView& v, double t, Outbox* out);
  void CheckSearchOver(const VehicleView& v, double t, Outbox* out);
  void TrackAvailability(const VehicleView& v, double p);
  void Publish(double t, Outbox* out);
  void MaybeReallocate(const VehicleView& v, double t, Outbox* out);
  std::vector<coordination::SearcherStatus> AvailableSearchers(const VehicleView& v) const;
  /// `available` and the searchers only the transport found lost, silent for less than
  /// lost_searcher_keeps_cells_s at protocol time p and searching when last heard: whose cells
  /// are not orphans yet.
  std::vector<types::AgentId> KeepingTheirCells(std::vector<types::AgentId> available,
                                                double p) const;
  void TakeOverOrphans(const VehicleView& v, double t, Outbox* out);
  /// The swarm as this agent sees it at mission time t, for the reallocator.
  SwarmView ViewAt(const VehicleView& v, double t) const;
  void MaybeDispatchRescue(const VehicleView& v, double t, Outbox* out);
  /// The rescuers as the dispatcher needs them: alive, mode, where.
  std::vector<RescuerView> Rescuers(const VehicleView& v) const;
  /// What the detection desk needs to know of the swarm at mission time t.
  DeskContext DeskAt(double t) const;
  bool SoleOtherSearcher(types::AgentId id) const;

  mission::Scenario scenario_;
  types::AgentId self_;
  mission::AgentSpec spec_;
  std::uint32_t incarnation_;
  BrainParams params_;
  double time_scale_;
  Routes routes_;  // its layer, levels, approach point and the legs of every way it flies
  physics::Terrain terrain_;
  planning::Polygon area_;
  planning::CoverageGrid grid_;
  SweepBound sweep_bound_;               // what peers could have swept, from their states
  std::uint64_t implausible_cells_ = 0;  // claims of cells no witnessed camera reached, dropped
  std::size_t held_reported_ = 0;        // held cells last said on swarm/event
  Peers peers_;                          // the membership and each peer's latest state
  coordination::Election election_;

  types::Allocation allocation_;
  std::vector<types::AgentId> owner_;
  std::vector<types::Region> planned_;  // regions whose sweep is in the plan
  PathFollower follower_;
  EventLog events_;
  CoveragePublisher publisher_;
  DetectionDesk desk_;
  RescueDispatcher dispatcher_;  // the leader's: survivors into tasks, tasks to rescuers
  Reallocator reallocator_;      // orphaned cells, their clocks, the leaderless takeover
  FlightState flight_ = FlightState::kGround;  // changed only by Go, along FlightTable()
  bool flown_ = false;
  bool low_battery_ = false;
  EnergyReserve energy_;
  double next_energy_check_s_ = 0.0;
  Eigen::Vector3d onward_W_ = Eigen::Vector3d::Zero();  // the velocity the plan flies on at
  bool descent_held_ = false;        // the plan held: into traffic the climb cannot top, or waiting
  double next_ready_check_s_ = 0.0;  // kReady: when its share of the area is looked at again
  bool going_home_ = false;
  int rescans_ = 0;
  bool search_complete_ = false;
  OperatorState operator_ = OperatorState::kFree;  // changed only by Apply

  TaskBook book_;  // the rescue tasks: the latest word on each, the one flown, those served
  double deliver_until_ = 0.0;

  std::unique_ptr<SearchStrategy> strategy_;  // chosen once, from the scenario

  types::AgentId last_leader_ = types::kNoAgent;
  double leader_since_p_ = 0.0;
  std::optional<double> exhausted_since_p_;            // no searcher able since (protocol s)
  double climb_m_ = 0.0;                               // giving way: above the planned level
  Eigen::Vector2d aside_W_ = Eigen::Vector2d::Zero();  // giving way: off the plan's column
  std::map<types::AgentId, int> ranks_;                // every agent's LayerRank
  double next_republish_p_ = 0.0;
  double next_report_p_ = 0.0;
};

}  // namespace swarm::brain
