// Fault campaigns in deterministic simulation: a mission flown by sim::MissionSim while faults from
// the harness' vocabulary are applied (timed, or drawn from the seed), with the swarm's
// invariants checked as it flies and the recovery figures measured. Pure: one scenario, one
// campaign and one seed give one result, so a failing seed replays exactly.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarm/sim/mission_sim.hpp"

namespace swarm::campaign {

/// The fault vocabulary, the same as the real-process harness'.
enum class FaultAction : std::uint8_t {
  kKill,           ///< SIGKILL: the agent stops, nobody is told
  kFreeze,         ///< SIGSTOP for the window, then SIGCONT
  kMotor,          ///< a motor cut (magnitude 0) or scaled for the window
  kBatteryDrain,   ///< the battery drains `magnitude` times as fast (critical when large)
  kSensorNoise,    ///< the camera's error rates times `magnitude`
  kCommsMute,      ///< the agent's radio off for the window
  kCrash,          ///< the agent fails and says so (emergency landing)
  kPartition,      ///< the network split in two for the window, then healed
  kGroundStation,  ///< the ground station killed, restarted after the window
};
constexpr int kFaultActions = 9;
const char* ToString(FaultAction a);
std::optional<FaultAction> FaultActionFromString(const std::string& s);

/// Whom a fault hits, resolved when it fires.
enum class TargetRule : std::uint8_t { kId, kLeader, kFollower, kRandom, kSearcher, kRescuer };
const char* ToString(TargetRule r);
std::optional<TargetRule> TargetRuleFromString(const std::string& s);

struct PlannedFault {
  FaultAction action = FaultAction::kKill;
  TargetRule target = TargetRule::kRandom;
  types::AgentId id = types::kNoAgent;  ///< for TargetRule::kId
  double at_s = 0.0;                    ///< mission time
  double duration_s = 30.0;             ///< the window, mission s (kill and crash: for ever)
  double magnitude = 0.0;               ///< motor scale, drain or noise factor
  int index = 0;                        ///< motor
};

/// Faults drawn from the seed: a count in [count_min, count_max], each of an action from
/// `actions`, at a time in [from_s, to_s], for a window in [duration_min_s, duration_max_s].
struct RandomFaults {
  int count_min = 0;
  int count_max = 0;
  double from_s = 0.0;
  double to_s = 0.0;
  std::vector<FaultAction> actions;
  double duration_min_s = 5.0;
  double duration_max_s = 60.0;
};

/// Message loss, duplication and latency, each drawn per run from its range.
struct NetworkFaults {
  double loss_min = 0.0, loss_max = 0.0;
  double duplicate_min = 0.0, duplicate_max = 0.0;
  double latency_min_s = 0.002, latency_max_s = 0.02;
};

/// The bounds the invariants hold the swarm to.
struct InvariantBounds {
  /// A connected majority has a leader again within this (protocol s) of losing it.
  double leader_within_s = 3.0;
  /// No two airborne agents closer than this, m.
  double min_separation_m = 2.0;
};

struct Campaign {
  std::string name = "campaign";
  std::vector<PlannedFault> timed;
  RandomFaults random;
  NetworkFaults network;
  InvariantBounds bounds;
  /// Mission time a run may take; 0: the scenario's max_duration_s plus 300 s.
  double max_mission_s = 0.0;
};

/// A fault as applied: its target resolved, and what was done.
struct AppliedFault {
  PlannedFault fault;
  types::AgentId target = types::kNoAgent;
  bool applied = false;  ///< false when nobody fitted the rule
  std::string what;
};

/// What a campaign or the fuzzer checks of a run: one name table (ToString) for every report.
enum class Invariant : std::uint8_t {
  kOneLeaderPerTerm,       ///< at most one leader per term
  kLeaderWithinBound,      ///< a leader again within the bound after a leader's fault
  kCellsHeld,              ///< every uncovered cell held by exactly one live searcher
  kDetectionDelivered,     ///< every report reaches the ground station
  kNoCollision,            ///< no two agents meet, no healthy one hits the ground
  kMissionCompletes,       ///< the mission's verdict is complete
  kScenarioValid,          ///< fuzz: the drawn scenario loads
  kNoStall,                ///< fuzz: the mission ends
  kEverySurvivorReported,  ///< fuzz: every survivor reported
  kNoHealthyCrash,         ///< fuzz: no agent without a fault fails
  kNoHealthyLoss,          ///< fuzz: no agent without a fault goes silent
  kMinSeparation,          ///< fuzz: agents in flight keep their separation
};
constexpr int kInvariants = 12;
const char* ToString(Invariant i);
std::optional<Invariant> InvariantFromString(const std::string& s);

struct Violation {
  Invariant invariant = Invariant::kMissionCompletes;
  std::string detail;
  double mission_time_s = 0.0;
};

/// Recovery figures of one run, protocol (wall) seconds: the same at every time scale.
struct RunMetrics {
  std::vector<double> detect_s;      ///< a silent failure until every connected peer knows
  std::vector<double> elect_s;       ///< a connected majority without a leader, each time
  std::vector<double> reallocate_s;  ///< a searcher's loss until an allocation without it
  /// The same waits counting only the time a quorum was connected (one that could act): a
  /// second fault that leaves no quorum stops this clock, not the one above.
  std::vector<double> reallocate_with_quorum_s;
  std::vector<double> coverage_lost;   ///< area fraction only the lost agent had swept
  int duplicate_survivor_reports = 0;  ///< reports beyond one per true survivor
};

struct RunResult {
  std::uint64_t seed = 0;
  bool completed = false;
  double mission_time_s = 0.0;
  double loss = 0.0, duplicate = 0.0;
  std::vector<AppliedFault> faults;
  std::vector<Violation> violations;
  RunMetrics metrics;
  double coverage = 0.0;
  int survivors_found = 0;
  int survivors_rescued = 0;
  double search_s = -1.0;         ///< mission time coverage reached 100 % (-1: never)
  double min_separation_m = 0.0;  ///< the closest two airborne agents came
  std::string outcome;            ///< the mission's verdict (ledger::Judge), its faults expected
};

/// True when `candidate` (of `role`) fits the rule, given the leader and, for kId, the id.
bool FitsTarget(TargetRule rule,
                types::AgentId candidate,
                types::Role role,
                types::AgentId wanted,
                types::AgentId leader);

/// The fault-hook message of a fault (motor, battery drain, sensor noise, radio, crash) for
/// `target`, from mission time t.
types::FaultCommand HookFault(const PlannedFault& f,
                              types::AgentId target,
                              std::uint64_t fault_id,
                              double t);

/// What a seed draws: the network's loss and duplication, and the faults (timed and random)
/// in time order. Both layers of the harness draw the same.
struct DrawnRun {
  double loss = 0.0;
  double duplicate = 0.0;
  std::vector<PlannedFault> faults;
};
DrawnRun DrawRun(const Campaign& campaign, std::uint64_t seed);

/// The leader invariant judged from observed states (a real run's log), not from the agents'
/// insides: at each instant, the agents within reach are those not absent (killed, frozen,
/// muted, cut off), not failed as they announced, and heard (a state under `stale_s` old: an
/// agent the observer cannot hear says nothing of the swarm). While they are more than half
/// the electorate (every agent but the announced failures), more than half of them must name
/// one of their own as leader. @returns the longest spell without
/// one after the first leader, in the states' time unit; nothing is owed while `blind` (the
/// observer was down).
struct ObservedState {
  double t = 0.0;
  types::AgentId agent = types::kNoAgent;
  types::AgentId leader = types::kNoAgent;
  bool failed = false;
};
struct Absence {
  types::AgentId agent = types::kNoAgent;
  double from = 0.0, to = 0.0;
};
double LongestLeaderlessSpell(const std::vector<ObservedState>& states,  // in time order
                              const std::vector<types::AgentId>& agents,
                              const std::vector<Absence>& absences,
                              const std::vector<std::pair<double, double>>& blind,
                              double stale_s = 1.0,
                              double step_s = 0.05);

/// Flies one seed of the campaign.
RunResult RunCampaignSeed(const mission::Scenario& scenario,
                          const Campaign& campaign,
                          std::uint64_t seed,
                          const sim::MissionSimParams& base = {});

}  // namespace swarm::campaign
