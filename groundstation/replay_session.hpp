// A recorded run played back: the mission's account rebuilt from its run log, the summary and
// the report written anew into another directory (never over the recorded ones). Headless it
// plays at once; in the console at a chosen speed (the recorded pace times the speed), which
// the operator changes or pauses while it plays.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "console_model.hpp"
#include "replay.hpp"

namespace swarm::gs {

struct ReplayPlan {
  std::string log_path;                       ///< the recorded gs_log.jsonl
  std::string out_dir;                        ///< where summary.json and report.html go (exists)
  coordination::MembershipParams membership;  ///< as live, from the scenario's state rate
  double command_timeout_s = 5.0;
  double speed = 1.0;  ///< console: recorded seconds per second
};

class ReplaySession {
 public:
  ReplaySession(const mission::Scenario& scenario, ReplayPlan plan);
  /// @returns false with *error naming the log when it cannot be read.
  bool Open(std::string* error);
  /// Every record at once, then the outputs; prints one line. @returns the exit status.
  int RunHeadless();
  /// In the console until the operator quits (or a stop signal). @returns the exit status.
  int RunInConsole();

 private:
  void Feed(const nlohmann::json& rec);
  /// summary.json and report.html. @returns the report's path, or why it was not written.
  std::string WriteOutputs(bool quiet);

  const mission::Scenario& scenario_;
  ReplayPlan plan_;
  RunLogReader reader_;
  ConsoleModel model_;
  std::size_t used_ = 0, records_ = 0;
  double end_s_ = 0.0;
};

}  // namespace swarm::gs
