// The ground station's account of a mission, from what it hears: coverage, detections (each
// counted once, by id), rescue tasks, agents' modes, leader and term; and when the mission is
// complete. Pure: the ground station and the mission simulation feed it alike.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "swarm/brain/sweep_bound.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/planning/coverage.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::ledger {

/// One survivor of the scenario's truth, as the reports account for it.
struct SurvivorAccount {
  int id = 0;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
  std::optional<double> reported_s;  ///< first report that names it
  bool rescued = false;              ///< a report naming it is in a delivered task
  /// Unreported but within the association distance of a report that names another survivor
  /// (one report covers both): that survivor's id.
  int covered_by = 0;
};

class MissionTracker {
 public:
  explicit MissionTracker(const mission::Scenario& scenario, double association_m = 15.0);

  void OnState(const types::AgentState& s);
  void OnCoverage(const types::CoverageState& c);
  /// @returns true if the detection is new and counts (with leader_relays, only a relayed copy
  /// counts, as the base hears only the leader); duplicates are counted and ignored.
  bool OnDetection(const types::Detection& d);
  void OnRescue(const types::RescueTask& r);
  /// Agents' events: `search_exhausted` says no searcher can search any more;
  /// `rescue_exhausted` that no rescuer can fly any more (checked against the rescuers' states
  /// and tasks: then the mission ends with what is left unserved);
  /// `fault_accepted` that its source was hit by an injected fault.
  void OnEvent(const types::Event& e);
  /// An agent hit by an injected fault (or killed by the harness): its failure is expected.
  void SetFaulted(types::AgentId id) { faulted_.insert(id); }
  const std::set<types::AgentId>& faulted() const { return faulted_; }
  const std::set<types::AgentId>& gone() const { return gone_; }
  /// Agents known to be gone (lost or failed) no longer hold up the end of the mission.
  void SetGone(types::AgentId id, bool gone);

  /// The closest two airborne agents came, as their states tell it: each state against every
  /// other airborne agent's last one (at most a second older), moved on along its velocity.
  /// A real-process mission's separation, to the states' rate; infinite until two fly.
  double min_separation_m() const { return min_separation_m_; }
  /// Who came closest, and when (mission s).
  types::AgentId closest_a() const { return closest_a_; }
  types::AgentId closest_b() const { return closest_b_; }
  double closest_s() const { return closest_s_; }
  double coverage() const { return grid_.CoveredFraction(); }
  /// Claims of cells no agent's reported camera could have seen: dropped (repeats counted).
  std::uint64_t implausible_coverage_claims() const { return implausible_claims_; }
  /// Distinct such cells held back now (no second agent or the leader confirmed them).
  std::size_t implausible_coverage_held() const { return bound_.held(); }
  const planning::CoverageGrid& grid() const { return grid_; }
  /// Mission time at which coverage reached 100 % (from the coverage message that completed it).
  std::optional<double> search_complete_s() const { return search_complete_s_; }
  /// Mission time at which the search ended short of the whole area: an agent said no searcher
  /// could search any more (`search_exhausted`: not after an abort; where packs are swapped, only
  /// once no searcher is alive) or that the mission's time was up (`search_timeout`), and every
  /// searcher is gone, failed or landed, so no one will sweep again. Unset once the area is
  /// searched out.
  std::optional<double> search_ended_s() const { return search_ended_s_; }
  /// The search ended short because the mission's time ran out (`search_timeout`).
  bool search_timed_out() const { return timeout_said_; }
  /// Mission time at which the rescue ended short: `rescue_exhausted` said, and every rescuer
  /// failed, gone, or on the ground having handed a task back.
  std::optional<double> rescue_ended_s() const { return rescue_ended_s_; }
  const std::map<std::uint64_t, types::Detection>& detections() const { return detections_; }
  std::uint64_t duplicate_detections() const { return duplicates_; }
  std::uint64_t unrelayed_detections() const { return unrelayed_; }
  /// Distinct survivors reported: reports by different agents closer than the association
  /// distance are one; one agent's reports are as many survivors.
  int SurvivorsReported() const;
  /// Survivors of the scenario's truth that a report names. A report names the one survivor
  /// nearest to it within the association distance: two survivors 10 m apart under one report
  /// are one found, not two.
  int TrueSurvivorsFound() const;
  /// Every survivor of the scenario's truth, in the scenario's order.
  std::vector<SurvivorAccount> Survivors() const;
  /// Detections that match no true survivor.
  int FalseReports() const;
  /// Mission time of the report that found the k-th true survivor, in order.
  std::vector<double> FindTimes() const;
  const std::map<std::uint32_t, types::RescueTask>& tasks() const { return tasks_; }
  /// Distinct reported survivors in delivered tasks.
  int SurvivorsRescued() const;
  /// Survivors of the scenario's truth whose report is in a delivered task.
  int TrueSurvivorsRescued() const;
  const std::map<types::AgentId, types::AgentState>& agents() const { return agents_; }
  types::AgentId leader() const { return leader_; }
  std::uint32_t term() const { return term_; }
  /// Agents heard, not gone, not failed.
  int AgentsAlive() const;
  /// Searched out (or the search ended short), every reported survivor served (or no rescuer
  /// left to serve them: `rescue_exhausted`), every agent on the ground (or gone). "Ended"
  /// rather: the verdict says whether it was complete.
  bool MissionComplete() const;
  /// When MissionComplete first held (mission time of the last sample that made it so).
  std::optional<double> completed_s() const { return completed_s_; }
  double last_time_s() const { return last_time_s_; }

 private:
  /// Whether `id` is the only searcher heard and not gone or failed.
  bool SoleLiveSearcher(types::AgentId id) const;
  void Update(double t);
  bool Rescued(std::uint64_t detection_id) const;
  bool NoSearcherLeft() const;
  bool NoRescuerLeft() const;
  /// Notes the search complete (at t, or later if a later time was heard) once every cell is.
  void CheckSearchComplete(double t);
  void Separation(const types::AgentState& s);
  /// Survivors the reports stand for (those in delivered tasks only, if rescued_only).
  int DistinctReports(bool rescued_only) const;
  /// Index in the scenario's survivors of the one `d` names, or -1.
  int NamedSurvivor(const types::Detection& d) const;

  const mission::Scenario& scenario_;
  double association_m_;
  planning::CoverageGrid grid_;
  brain::SweepBound bound_;  // what the agents could have swept, from their states
  std::uint64_t implausible_claims_ = 0;
  std::optional<double> search_complete_s_;
  std::optional<double> search_ended_s_;
  bool exhausted_said_ = false;  // search_exhausted or search_timeout heard
  bool timeout_said_ = false;
  bool rescue_exhausted_said_ = false;
  std::optional<double> rescue_ended_s_;
  std::map<std::uint64_t, types::Detection> detections_;
  std::uint64_t duplicates_ = 0;
  std::uint64_t unrelayed_ = 0;
  std::map<std::uint32_t, types::RescueTask> tasks_;
  std::map<types::AgentId, types::AgentState> agents_;
  std::set<types::AgentId> gone_;
  std::set<types::AgentId> faulted_;
  types::AgentId leader_ = types::kNoAgent;
  std::uint32_t term_ = 0;
  std::optional<double> completed_s_;
  double last_time_s_ = 0.0;
  double min_separation_m_ = std::numeric_limits<double>::infinity();
  types::AgentId closest_a_ = types::kNoAgent, closest_b_ = types::kNoAgent;
  double closest_s_ = 0.0;
};

}  // namespace swarm::ledger
