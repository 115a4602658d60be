// swarm_gs: the ground station. On a terminal it is the operator console (roster, map, alerts,
// one-key commands with confirmation); headless (--headless, or without a terminal) it prints
// a live roster. Either way it records every sample it receives to a JSON Lines run log,
// acknowledges survivor reports, and on --until (or a signal, or the operator's quit) exits
// with a JSON summary and the mission report. --replay plays a run log back, in the console
// at a chosen speed or headless at once, and writes the report anew.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "console_model.hpp"
#include "console_ui.hpp"
#include "replay_session.hpp"
#include "report.hpp"
#include "roster.hpp"
#include "scripted.hpp"
#include "station.hpp"
#include "swarm/app/inbox.hpp"
#include "swarm/app/json.hpp"
#include "swarm/app/process.hpp"
#include "swarm/comms/id_quota.hpp"
#include "swarm/comms/pubsub.hpp"
#include "swarm/coordination/claim_screen.hpp"

namespace {

namespace app = swarm::app;
namespace comms = swarm::comms;
namespace brain = swarm::brain;
namespace ledger = swarm::ledger;
namespace gs = swarm::gs;
namespace topics = swarm::comms::topics;
namespace types = swarm::types;
using nlohmann::json;

struct Options {
  std::string scenario;
  std::string until;
  double timeout_s = 0.0;
  std::string run_dir;  // empty: runs/<scenario>-<time>, or for a replay beside the log
  bool resume = false;
  bool start_when_discovered = false;
  double roster_period_s = 1.0;
  std::int64_t epoch_unix_ns = 0;
  double time_scale = 0.0;
  bool quiet = false;
  bool no_report = false;
  bool headless = false;
  bool console = false;
  bool allow_faults = false;
  double command_timeout_s = 5.0;
  std::string replay;                   // a run log to replay instead of listening
  std::vector<std::string> command_at;  // scripted commands, T:KIND[:ID]
  double replay_speed = 1.0;
  app::DdsOptions dds;
};

bool UseConsole(const Options& o) {
  if (o.headless) return false;
  return o.console || (isatty(STDIN_FILENO) && isatty(STDOUT_FILENO));
}

// In the console the terminal is the screen: logs go to a file in the run directory.
void LogToFile(const std::string& path) {
  try {
    auto logger = spdlog::basic_logger_mt("gs", path);
    spdlog::set_default_logger(logger);
    spdlog::set_pattern("%H:%M:%S.%e [gs] %l %v");
    spdlog::flush_every(std::chrono::seconds(1));
  } catch (const spdlog::spdlog_ex&) {
    spdlog::set_level(spdlog::level::off);
  }
}

// Replays a recorded run log (--replay) into another directory: see gs::ReplaySession.
int Replay(const Options& o, const swarm::mission::Scenario& scenario) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path log_path(o.replay);
  if (!fs::is_regular_file(log_path, ec)) {
    std::cerr << o.replay << ": --replay: no such run log\n";
    return app::kExitUsage;
  }
  gs::ReplayPlan plan;
  plan.log_path = o.replay;
  plan.out_dir = o.run_dir.empty() ? (log_path.parent_path() / "replay").string() : o.run_dir;
  plan.command_timeout_s = o.command_timeout_s;
  plan.speed = o.replay_speed;
  if (fs::exists(plan.out_dir, ec) && fs::equivalent(plan.out_dir, log_path.parent_path(), ec)) {
    std::cerr << plan.out_dir
              << ": --run-dir: the recorded run's own directory; replay writes elsewhere\n";
    return app::kExitUsage;
  }
  std::string error;
  comms::NodeConfig config;  // the membership as live, from the scenario's state rate
  if (app::MakeNodeConfig(o.dds, scenario, "replay", comms::kGroundStationParticipant, &config,
                          &error)) {
    plan.membership.suspect_after_s = config.timing.state_lease_s();
    plan.membership.lost_after_s = app::MemberLostAfterS(config);
  }
  gs::ReplaySession session(scenario, plan);
  if (!app::MakeDirs(plan.out_dir, &error) || !session.Open(&error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  if (!UseConsole(o)) return session.RunHeadless();
  LogToFile(plan.out_dir + "/gs_console.log");
  return session.RunInConsole();
}

// The command line's --until and --command-at, parsed and checked against the scenario.
bool ParseScript(const Options& o,
                 const swarm::mission::Scenario& scenario,
                 gs::StationOptions* so,
                 std::string* error) {
  so->until_text = o.until;
  if (so->until_text.empty() && o.headless) so->until_text = "mission-complete";
  if (!so->until_text.empty()) {
    so->until = gs::ParseUntil(so->until_text, error);
    if (!so->until) return false;
  }
  for (const std::string& text : o.command_at) {
    const auto c = gs::ParseScriptedCommand(text, error);
    if (!c) return false;
    if (c->target != types::kNoAgent && scenario.FindAgent(c->target) == nullptr) {
      *error = o.scenario + ": agents: no agent with id " + std::to_string(c->target) +
               " (--command-at " + text + ")";
      return false;
    }
    so->scripted.push_back(*c);
  }
  return true;
}

// The run directory, made. What a ground station recorded is never written over: a directory
// that holds another run's log is refused, unless --resume says this is that run, carried on.
bool PrepareRunDir(const Options& o,
                   const swarm::mission::Scenario& scenario,
                   gs::StationOptions* so,
                   std::string* error) {
  so->run_dir = o.run_dir;
  if (so->run_dir.empty()) {
    so->run_dir = app::DefaultRunDir(scenario.name);
    std::cerr << "ground station: recording the run in " << so->run_dir << "\n";
  }
  std::error_code ec;
  const std::string recorded = so->run_dir + "/gs_log.jsonl";
  if (!o.resume && std::filesystem::exists(recorded, ec)) {
    *error = recorded +
             ": --run-dir: holds an earlier run's log; choose another directory, or --resume to "
             "carry that run on (nothing was changed)";
    return false;
  }
  return app::MakeDirs(so->run_dir, error);
}

int Run(const Options& o) {
  auto scenario = std::make_unique<swarm::mission::Scenario>();
  if (!app::LoadScenarioOrReport(o.scenario, scenario.get())) return app::kExitUsage;
  if (o.time_scale > 0.0) scenario->time_scale = o.time_scale;
  if (!o.replay.empty()) return Replay(o, *scenario);
  std::string error;
  gs::StationOptions so;
  if (!ParseScript(o, *scenario, &so, &error) ||
      !app::MakeNodeConfig(o.dds, *scenario, "ground_station", comms::kGroundStationParticipant,
                           &so.node, &error) ||
      !PrepareRunDir(o, *scenario, &so, &error)) {
    std::cerr << error << "\n";
    return app::kExitUsage;
  }
  so.resume = o.resume;
  so.console = UseConsole(o);
  so.timeout_s = o.timeout_s;
  so.start_when_discovered = o.start_when_discovered;
  so.roster_period_s = o.roster_period_s;
  so.epoch_unix_ns = o.epoch_unix_ns;
  so.time_scale = o.time_scale;
  so.quiet = o.quiet;
  so.no_report = o.no_report;
  so.allow_faults = o.allow_faults;
  so.command_timeout_s = o.command_timeout_s;
  if (so.console) LogToFile(so.run_dir + "/gs_console.log");
  int code = app::kExitFailure;
  auto station = gs::Station::Init(std::move(so), std::move(scenario), &error, &code);
  if (!station) {
    std::cerr << error << "\n";
    return code;
  }
  while (true) {
    const double now = app::MonotonicNowS();
    if (!station->Step(now)) break;
    app::SleepUntil(now + 0.02);
  }
  code = station->Finish();
  app::ExitIfTeardownHangs(5.0, code);  // everything is written; only the middleware is left
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  app::InstallStopSignals();
  CLI::App cli{
      "swarmsar ground station: the operator console on a terminal, headless otherwise; run "
      "log, survivor acknowledgements, summary and report"};
  Options o;
  cli.add_option("--scenario", o.scenario, "scenario file (YAML)")->required();
  cli.add_flag("--headless", o.headless,
               "no console, for scripts: print the roster, exit when the mission is complete "
               "(unless --until says otherwise) with a JSON summary");
  cli.add_flag("--console", o.console, "the console even when stdin/stdout is not a terminal");
  cli.add_option("--until", o.until,
                 "exit when all clauses hold: mission-complete, all-discovered, discovered>=N, "
                 "lost>=N, elapsed>=SECONDS (comma-separated)");
  cli.add_option("--timeout", o.timeout_s, "give up after SECONDS (exit code 3)")
      ->check(CLI::NonNegativeNumber);
  cli.add_option("--run-dir", o.run_dir,
                 "where gs_log.jsonl, summary.json and report.html go (default: "
                 "runs/<scenario>-<time>); one that holds a run's log is refused");
  cli.add_flag("--start-when-discovered", o.start_when_discovered,
               "send the start command once every agent of the scenario is discovered (for "
               "agents started with --wait-start, e.g. on other hosts)");
  cli.add_flag("--resume", o.resume,
               "carry on the run recorded in --run-dir (a ground station restarted after it "
               "stopped): its log is appended to; summary.json and report.html are rewritten");
  cli.add_option("--epoch-unix-ns", o.epoch_unix_ns,
                 "wall-clock instant of mission time 0, when the agents were given it (default: "
                 "the console's start command sets it)");
  cli.add_flag("--no-report", o.no_report, "do not write report.html");
  cli.add_flag("--allow-faults", o.allow_faults,
               "offer fault injection in the console (agents still need --accept-faults or the "
               "scenario's fault_injection)");
  cli.add_option("--command-timeout", o.command_timeout_s,
                 "seconds a command waits for its targets' answers before it is timed out")
      ->check(CLI::Range(0.5, 600.0));
  cli.add_option("--command-at", o.command_at,
                 "T:KIND[:ID]: at mission time T send KIND (land, return, hold, resume, abort) to "
                 "agent ID, or to every agent (repeatable; scripted operators)");
  cli.add_option("--replay", o.replay,
                 "replay a recorded gs_log.jsonl: in the console at --replay-speed, headless at "
                 "once; summary.json and report.html are rebuilt in --run-dir (default: a "
                 "replay/ directory beside the log)");
  cli.add_option("--replay-speed", o.replay_speed,
                 "console replay: recorded seconds per second (+/- change it while playing)")
      ->check(CLI::Range(0.125, 1024.0));
  cli.add_option("--time-scale", o.time_scale,
                 "mission seconds per wall second (default: the scenario's)")
      ->check(CLI::Range(swarm::types::kMinTimeScale, swarm::types::kMaxTimeScale));
  cli.add_option("--roster-period", o.roster_period_s, "headless: seconds between roster prints")
      ->check(CLI::Range(0.05, 3600.0));
  cli.add_flag("--quiet", o.quiet, "headless: print only the final roster and summary");
  app::AddDdsOptions(&cli, &o.dds);
  if (const auto rc = app::ParseCommandLine(&cli, argc, argv)) return *rc;
  if (o.headless && o.console) {
    std::cerr << "--headless and --console exclude each other\n";
    return app::kExitUsage;
  }
  spdlog::set_pattern("%H:%M:%S.%e [gs] %^%l%$ %v");
  return Run(o);
}
