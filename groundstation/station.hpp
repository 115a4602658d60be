// The live ground station: its node, listeners and command bus, the run log, the console model
// and (on a terminal) the console. Init opens everything, Step is one pass of the run loop
// (drain what was heard, screen and record it, acknowledge reports, tick the membership, send
// what is due, draw), Finish writes the summary and the report and gives the exit status.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_bus.hpp"
#include "console_model.hpp"
#include "console_ui.hpp"
#include "listeners.hpp"
#include "roster.hpp"
#include "scripted.hpp"
#include "swarm/app/inbox.hpp"
#include "swarm/app/process.hpp"
#include "swarm/comms/id_quota.hpp"
#include "swarm/coordination/claim_screen.hpp"

namespace swarm::gs {

/// What the command line decided, parsed and checked.
struct StationOptions {
  comms::NodeConfig node;
  std::string run_dir;  ///< exists; its run log is new unless `resume`
  bool resume = false;
  bool console = false;  ///< the operator console (else headless)
  std::string until_text;
  std::optional<std::vector<UntilClause>> until;
  std::vector<ScriptedCommand> scripted;
  double timeout_s = 0.0;  ///< 0: none
  bool start_when_discovered = false;
  double roster_period_s = 1.0;
  std::int64_t epoch_unix_ns = 0;  ///< 0: the console's start command sets it
  double time_scale = 0.0;         ///< 0: the scenario's (also for a scenario loaded later)
  bool quiet = false;
  bool no_report = false;
  bool allow_faults = false;
  double command_timeout_s = 5.0;
};

class Station {
 public:
  /// @returns nullptr with *error set and *exit_code (kExitUsage, kExitFailure) on failure.
  static std::unique_ptr<Station> Init(StationOptions options,
                                       std::unique_ptr<mission::Scenario> scenario,
                                       std::string* error,
                                       int* exit_code);
  /// One pass of the run loop at monotonic time now_s. @returns false when the run is over.
  bool Step(double now_s);
  /// Summary, report and the exit status (the verdict when waiting for the mission's end).
  int Finish();

 private:
  Station(StationOptions options, std::unique_ptr<mission::Scenario> scenario);
  bool Open(std::string* error, int* exit_code);
  void Record(Incoming& in);
  std::optional<std::string> Disbelieved(const Incoming& in);
  void Take(Incoming& in, nlohmann::json* rec);
  void TakeDetection(const types::Detection& d, double t_s, nlohmann::json* rec);
  void LogMemberEvents(double now_s);
  void SendDue(double now_s);
  bool Complete(double now_s);
  bool Face(double now_s);
  void PrintRoster(double now_s);
  bool Act(const OperatorAction& a, double now_s);
  void LoadScenario(const std::string& path);
  bool FaultsAllowed() const;
  nlohmann::json SummaryJson(const std::string& why, double end_s) const;
  std::string WriteReportFile(const nlohmann::json& summary) const;
  int ExitCode() const;

  StationOptions o_;
  std::unique_ptr<mission::Scenario> scenario_;
  std::string log_path_;
  std::ofstream log_;
  double t0_ = 0.0;
  std::unique_ptr<comms::Node> node_;
  app::Inbox<Incoming> inbox_;
  std::unique_ptr<Listeners> listeners_;
  coordination::MembershipParams membership_;
  std::unique_ptr<ConsoleModel> model_;
  std::unique_ptr<comms::Writer<comms::topics::DetectionAckTopic>> ack_w_;
  std::unique_ptr<CommandBus> bus_;
  app::MissionClock clock_{};
  bool start_sent_ = false;
  std::map<comms::WriterKey, types::AgentId> writer_agent_;
  coordination::ClaimScreen screen_;   // what no honest agent says, across samples
  comms::NewIdQuota detection_quota_;  // how fast one writer may report new survivors
  nlohmann::json member_events_ = nlohmann::json::array();
  std::unique_ptr<ConsoleUi> ui_;
  UiStatus status_;
  double next_roster_s_ = 0.0, next_draw_s_ = 0.0;
  std::string reason_ = "signal";
  bool reported_complete_ = false;
  int detection_writers_ = 0;
  double writers_changed_s_ = 0.0;
  std::set<std::uint32_t> delivered_tasks_;
};

}  // namespace swarm::gs
