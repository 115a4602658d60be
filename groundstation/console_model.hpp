// The operator console's state model: samples in (states, coverage, detections, rescue tasks,
// events, command acknowledgements, membership, rejected samples), roster rows, alerts,
// mission totals and command outcomes out. Pure: the live ground station, the headless one and
// the replay feed it alike, with their own notion of "now" (monotonic seconds).
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "roster.hpp"
#include "swarm/coordination/membership.hpp"
#include "swarm/ledger/tracker.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::gs {

struct Alert {
  double now_s = 0.0;           ///< console time it was raised
  double mission_time_s = 0.0;  ///< mission time it refers to (NaN when unknown)
  types::Severity severity = types::Severity::kInfo;
  std::string kind;  ///< agent_lost, leader, low_battery, reallocation, detection, ...
  types::AgentId source = types::kNoAgent;
  std::string text;
};

/// One vehicle's row of the roster, as the operator sees it.
struct RosterRow {
  types::AgentId id = types::kNoAgent;
  types::Role role = types::Role::kSearch;
  bool heard = false;
  coordination::MemberStatus status = coordination::MemberStatus::kAlive;
  types::AgentState state;  ///< the latest accepted
  double link_age_s = 0.0;  ///< since last heard
  double speed_m_s = 0.0;
  double heading_rad = 0.0;  ///< of the velocity (of the attitude when hovering), ENU, from x
  bool leader = false;
  std::string task;        ///< what it is doing, in a few words
  double progress = -1.0;  ///< 0..1 of that task; negative when not meaningful
};

enum class Outcome : std::uint8_t { kPending, kDone, kFailed, kTimedOut };
const char* ToString(Outcome o);

/// A command (or fault) the console sent, and how each target answered.
struct TrackedCommand {
  std::uint64_t id = 0;
  std::string label;  ///< e.g. "hold all", "return to base 3"
  double sent_s = 0.0;
  struct Answer {
    Outcome outcome = Outcome::kPending;
    std::string reason;
  };
  std::map<types::AgentId, Answer> targets;
  /// Done when every target accepted; failed when any refused; timed out when any stayed
  /// silent past the timeout; pending until then.
  Outcome Overall() const;
};

class ConsoleModel {
 public:
  ConsoleModel(const mission::Scenario& scenario,
               const coordination::MembershipParams& membership,
               double command_timeout_s = 5.0);

  // --- Samples in. `now_s`: the console's monotonic time of reception.
  void OnState(const types::AgentState& s, double now_s);
  void OnCoverage(const types::CoverageState& c, double now_s);
  /// @returns true if the report is new and counts (see MissionTracker::OnDetection).
  bool OnDetection(const types::Detection& d, double now_s);
  void OnRescue(const types::RescueTask& r, double now_s);
  void OnEvent(const types::Event& e, double now_s);
  void OnCommandAck(const types::CommandAck& a, double now_s);
  /// The transport says the agent's state writer is gone.
  void OnTransportLost(types::AgentId id, double now_s);
  /// A sample the edge refused (malformed, out of range, ...): counted, never trusted.
  void OnRejected(const std::string& topic, const std::string& why, double now_s);
  /// An agent states another scenario's digest: an alarm, once per agent.
  void OnScenarioMismatch(types::AgentId id, const std::string& why, double now_s);
  /// Membership and command timeouts. @returns the membership events of this tick (and of
  /// the samples since the last tick), for the run log.
  std::vector<coordination::MemberEvent> Tick(double now_s);

  /// A command (or fault) sent to `targets`.
  void CommandSent(std::uint64_t id,
                   const std::string& label,
                   const std::vector<types::AgentId>& targets,
                   double now_s);

  // --- Out.
  std::vector<RosterRow> Rows(double now_s) const;
  const std::deque<Alert>& alerts() const { return alerts_; }
  const std::map<std::uint64_t, TrackedCommand>& commands() const { return commands_; }
  const ledger::MissionTracker& tracker() const { return tracker_; }
  const Roster& roster() const { return roster_; }
  Roster& roster() { return roster_; }
  const mission::Scenario& scenario() const { return scenario_; }
  /// Where each agent has been (W), one point every few metres, oldest first.
  const std::map<types::AgentId, std::vector<Eigen::Vector2d>>& tracks() const { return tracks_; }
  /// Possible survivors the swarm sighted (not yet reports), W.
  const std::vector<Eigen::Vector2d>& sightings() const { return sightings_; }
  /// Rejected samples by topic.
  const std::map<std::string, std::uint64_t>& rejected() const { return rejected_; }
  std::uint64_t RejectedTotal() const;
  /// The latest mission time heard from anyone.
  double mission_time_s() const { return mission_time_s_; }
  /// Agents ids of the scenario that are alive (heard, not lost or failed).
  std::vector<types::AgentId> LiveAgents() const;

  static constexpr std::size_t kMaxAlerts = 500;
  static constexpr double kTrackStepM = 5.0;
  static constexpr std::size_t kMaxTrackPoints = 4000;

 private:
  void Raise(double now_s,
             double mission_t,
             types::Severity sev,
             const std::string& kind,
             types::AgentId source,
             const std::string& text);
  void HandleMember(const std::vector<coordination::MemberEvent>& events, double now_s);

  const mission::Scenario& scenario_;
  double command_timeout_s_;
  Roster roster_;
  ledger::MissionTracker tracker_;
  std::deque<Alert> alerts_;
  std::map<std::uint64_t, TrackedCommand> commands_;
  std::map<types::AgentId, std::vector<Eigen::Vector2d>> tracks_;
  std::vector<Eigen::Vector2d> sightings_;
  std::map<std::string, std::uint64_t> rejected_;
  std::set<types::AgentId> mismatched_;   // agents alarmed for another scenario
  std::set<std::uint64_t> foreign_acks_;  // answers to commands this station never sent
  std::map<types::AgentId, double> coverage_by_agent_;  // each searcher's view, 0..1
  std::map<types::AgentId, bool> low_battery_;
  std::map<std::uint32_t, types::RescueStatus> task_status_;
  std::map<std::uint32_t, double> task_start_distance_m_;
  std::vector<coordination::MemberEvent> pending_events_;
  types::AgentId leader_ = types::kNoAgent;
  std::uint32_t term_ = 0;
  double mission_time_s_ = 0.0;
};

}  // namespace swarm::gs
