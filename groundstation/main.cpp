// swarm_gs: the ground station. This build runs headless: it prints a live roster, records
// every sample it receives to a JSON Lines run log, and on --until (or a signal) exits with a
// JSON summary.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "report.hpp"
#include "roster.hpp"
#include "swarm/app/inbox.hpp"
#include "swarm/app/json.hpp"
#include "swarm/app/process.hpp"
#include "swarm/brain/tracker.hpp"
#include "swarm/comms/pubsub.hpp"

namespace {

namespace app = swarm::app;
namespace comms = swarm::comms;
namespace topics = swarm::comms::topics;
using nlohmann::json;

struct Options {
  std::string scenario;
  std::string until;
  double timeout_s = 0.0;
  std::string run_dir = ".";
  double roster_period_s = 1.0;
  std::int64_t epoch_unix_ns = 0;
  double time_scale = 0.0;
  bool quiet = false;
  bool no_report = false;
  std::string replay;  // a run log to replay instead of listening
  app::DdsOptions dds;
};

struct Incoming {
  std::string topic;
  double t_s = 0.0;  // monotonic
  json sample;       // null for a liveliness loss
  std::optional<swarm::types::AgentState> state;
  std::optional<swarm::types::CoverageState> coverage;
  std::optional<swarm::types::Detection> detection;
  std::optional<swarm::types::RescueTask> rescue;
  std::optional<swarm::types::Event> event;
  bool writer_lost = false;
  bool rejected = false;
  comms::WriterKey writer{};
};

// Readers for every topic the ground station records.
class Listeners {
 public:
  Listeners(comms::Node* node, app::Inbox<Incoming>* inbox) : node_(node), inbox_(inbox) {}

  bool Start(std::string* error) {
    return Add<topics::State>(&state_, error) && Add<topics::Election>(&election_, error) &&
           Add<topics::AllocationTopic>(&allocation_, error) &&
           Add<topics::Coverage>(&coverage_, error) &&
           Add<topics::DetectionTopic>(&detection_, error) &&
           Add<topics::DetectionAckTopic>(&detection_ack_, error) &&
           Add<topics::Rescue>(&rescue_, error) &&
           Add<topics::CommandAckTopic>(&command_ack_, error) &&
           Add<topics::EventTopic>(&event_, error);
  }

  json Counters() const {
    json out = json::object();
    Count(out, state_);
    Count(out, election_);
    Count(out, allocation_);
    Count(out, coverage_);
    Count(out, detection_);
    Count(out, detection_ack_);
    Count(out, rescue_);
    Count(out, command_ack_);
    Count(out, event_);
    return out;
  }

 private:
  template <typename Topic>
  bool Add(std::unique_ptr<comms::Reader<Topic>>* reader, std::string* error) {
    typename comms::Reader<Topic>::Callbacks cb;
    cb.on_sample = [this](const typename Topic::Core& v, const comms::SampleMeta& m) {
      Incoming in;
      in.topic = Topic::kName;
      in.t_s = app::MonotonicNowS();
      in.writer = m.writer;
      if constexpr (std::is_same_v<Topic, topics::State>) in.state = v;
      if constexpr (std::is_same_v<Topic, topics::Coverage>) {
        // The log keeps the bitset as base64 (a list of cells would be ten times larger).
        in.coverage = v;
        std::size_t swept = 0;
        for (auto byte : v.swept_bits) swept += static_cast<std::size_t>(__builtin_popcount(byte));
        in.sample = {{"agent_id", v.agent_id},
                     {"seq", v.seq},
                     {"mission_time_s", v.mission_time_s},
                     {"cols", v.cols},
                     {"rows", v.rows},
                     {"swept_cell_count", swept},
                     {"swept_bits_b64", app::Base64(v.swept_bits)}};
      } else {
        in.sample = app::ToJson(v);
      }
      if constexpr (std::is_same_v<Topic, topics::DetectionTopic>) in.detection = v;
      if constexpr (std::is_same_v<Topic, topics::Rescue>) in.rescue = v;
      if constexpr (std::is_same_v<Topic, topics::EventTopic>) in.event = v;
      inbox_->Push(std::move(in));
    };
    cb.on_writer_lost = [this](const comms::WriterKey& w) {
      Incoming in;
      in.topic = Topic::kName;
      in.t_s = app::MonotonicNowS();
      in.writer_lost = true;
      in.writer = w;
      inbox_->Push(std::move(in));
    };
    cb.on_rejected = [this](const std::string& why, const comms::SampleMeta& m) {
      Incoming in;
      in.topic = Topic::kName;
      in.t_s = app::MonotonicNowS();
      in.rejected = true;
      in.sample = why;
      in.writer = m.writer;
      inbox_->Push(std::move(in));
    };
    *reader = comms::Reader<Topic>::Create(node_, std::move(cb), error);
    return *reader != nullptr;
  }

  template <typename Topic>
  static void Count(json& out, const std::unique_ptr<comms::Reader<Topic>>& r) {
    const comms::ReaderCounters c = r->counters();
    out[Topic::kName] = {{"accepted", c.accepted},
                         {"rejected", c.rejected},
                         {"lost_by_transport", c.lost_by_transport},
                         {"deadline_missed", c.deadline_missed},
                         {"writers_lost", c.writers_lost}};
  }

  comms::Node* node_;
  app::Inbox<Incoming>* inbox_;
  std::unique_ptr<comms::Reader<topics::State>> state_;
  std::unique_ptr<comms::Reader<topics::Election>> election_;
  std::unique_ptr<comms::Reader<topics::AllocationTopic>> allocation_;
  std::unique_ptr<comms::Reader<topics::Coverage>> coverage_;
  std::unique_ptr<comms::Reader<topics::DetectionTopic>> detection_;
  std::unique_ptr<comms::Reader<topics::DetectionAckTopic>> detection_ack_;
  std::unique_ptr<comms::Reader<topics::Rescue>> rescue_;
  std::unique_ptr<comms::Reader<topics::CommandAckTopic>> command_ack_;
  std::unique_ptr<comms::Reader<topics::EventTopic>> event_;
};

// Replays a recorded run log: the mission's account rebuilt from it, summary and report
// written anew into the run directory (never over the recorded ones).
int Replay(const Options& o, const swarm::mission::Scenario& scenario) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path log_path(o.replay);
  if (!fs::is_regular_file(log_path, ec)) {
    std::cerr << o.replay << ": --replay: no such run log\n";
    return app::kExitUsage;
  }
  const std::string dir =
      o.run_dir == "." ? (log_path.parent_path() / "replay").string() : o.run_dir;
  if (fs::exists(dir, ec) && fs::equivalent(dir, log_path.parent_path(), ec)) {
    std::cerr << dir << ": --run-dir: the recorded run's own directory; replay writes elsewhere\n";
    return app::kExitUsage;
  }
  std::string error;
  if (!app::MakeDirs(dir, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  swarm::brain::MissionTracker tracker(scenario);
  std::ifstream in(o.replay);
  std::string line;
  std::size_t lines = 0, used = 0, bad = 0;
  double end_s = 0.0;
  while (std::getline(in, line)) {
    ++lines;
    const json rec = json::parse(line, nullptr, false);
    if (rec.is_discarded() || !rec.is_object()) {
      ++bad;  // a torn last line, or not ours
      continue;
    }
    const std::string kind = rec.value("kind", ""), topic = rec.value("topic", "");
    if (kind == "member") {
      const std::string ev = rec.value("event", "");
      const auto id = static_cast<swarm::types::AgentId>(rec.value("agent_id", 0));
      if (ev == "lost" || ev == "failed") tracker.SetGone(id, true);
      if (ev == "rejoined" || ev == "restarted") tracker.SetGone(id, false);
      ++used;
      continue;
    }
    if (kind != "sample" || !rec.contains("sample")) continue;
    const json& sm = rec["sample"];
    bool ok = true;
    if (topic == "swarm/state") {
      swarm::types::AgentState s;
      ok = app::FromJson(sm, &s);
      if (ok) tracker.OnState(s);
    } else if (topic == "swarm/coverage") {
      swarm::types::CoverageState c;
      ok = app::FromJson(sm, &c);
      if (ok) tracker.OnCoverage(c);
    } else if (topic == "swarm/detection") {
      swarm::types::Detection d;
      ok = app::FromJson(sm, &d);
      if (ok) tracker.OnDetection(d);
    } else if (topic == "swarm/rescue") {
      swarm::types::RescueTask r;
      ok = app::FromJson(sm, &r);
      if (ok) tracker.OnRescue(r);
    } else {
      continue;
    }
    if (ok) {
      ++used;
      end_s = std::max(end_s, tracker.last_time_s());
    } else {
      ++bad;
    }
  }
  const json summary = {
      {"scenario", scenario.name}, {"source", scenario.source},
      {"reason", "replay"},        {"replay_of", o.replay},
      {"log_lines", lines},        {"records_used", used},
      {"records_unreadable", bad}, {"mission", swarm::gs::MissionJson(scenario, tracker, end_s)}};
  std::ofstream(dir + "/summary.json") << summary.dump(2) << "\n";
  const std::string report = dir + "/report.html";
  if (!swarm::gs::WriteReport(scenario, tracker, o.replay, summary, report, &error)) {
    std::cerr << "report not written: " << error << "\n";
    return app::kExitFailure;
  }
  std::cout << "replayed " << used << " records of " << lines << " lines (" << bad
            << " unreadable); mission " << (tracker.MissionComplete() ? "complete" : "not complete")
            << "; report: " << report << std::endl;
  return app::kExitOk;
}

int Run(const Options& o) {
  swarm::mission::Scenario scenario;
  if (!app::LoadScenarioOrReport(o.scenario, &scenario)) return app::kExitUsage;
  if (o.time_scale > 0.0) scenario.time_scale = o.time_scale;
  if (!o.replay.empty()) return Replay(o, scenario);
  std::string error;
  std::optional<std::vector<swarm::gs::UntilClause>> until;
  if (!o.until.empty()) {
    until = swarm::gs::ParseUntil(o.until, &error);
    if (!until) {
      std::cerr << error << "\n";
      return app::kExitUsage;
    }
  }
  comms::NodeConfig config;
  if (!app::MakeNodeConfig(o.dds, scenario, "ground_station", comms::kGroundStationParticipant,
                           &config, &error) ||
      !app::MakeDirs(o.run_dir, &error)) {
    std::cerr << error << "\n";
    return app::kExitUsage;
  }
  const std::string log_path = o.run_dir + "/gs_log.jsonl";
  std::ofstream log(log_path, std::ios::app);
  if (!log) {
    std::cerr << log_path << ": cannot open the run log for writing\n";
    return app::kExitFailure;
  }
  const double t0 = app::MonotonicNowS();
  auto node = comms::Node::Create(config, &error);
  if (!node) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  app::Inbox<Incoming> inbox;
  Listeners listeners(node.get(), &inbox);
  if (!listeners.Start(&error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }

  swarm::coordination::MembershipParams mp;
  mp.suspect_after_s = config.timing.state_lease_s();
  mp.lost_after_s = 2.0 * config.timing.state_lease_s() + config.participant_lease_s;
  swarm::gs::Roster roster(scenario, mp);
  swarm::brain::MissionTracker tracker(scenario);
  auto ack_w = comms::Writer<topics::DetectionAckTopic>::Create(node.get(), &error);
  if (!ack_w) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  const app::MissionClock clock{o.epoch_unix_ns != 0 ? o.epoch_unix_ns : app::WallNowNs(),
                                scenario.time_scale};
  std::set<std::uint32_t> delivered_tasks;
  std::map<comms::WriterKey, swarm::types::AgentId> writer_agent;
  json member_events = json::array();

  log << json{{"t_s", 0.0},
              {"kind", "start"},
              {"scenario", scenario.name},
              {"source", scenario.source},
              {"domain", config.domain_id},
              {"transport", comms::ToString(config.transport)},
              {"unix_ns", app::WallNowNs()}}
             .dump()
      << "\n";
  double next_roster_s = t0 + o.roster_period_s;
  std::string reason = "signal";
  std::vector<swarm::coordination::MemberEvent> events;
  while (true) {
    const double now = app::MonotonicNowS();
    events.clear();
    for (Incoming& in : inbox.Drain()) {
      json rec = {
          {"t_s", in.t_s - t0}, {"topic", in.topic}, {"writer", comms::ToString(in.writer)}};
      if (in.writer_lost) {
        rec["kind"] = "writer_lost";
        const auto it = writer_agent.find(in.writer);
        if (it != writer_agent.end()) {
          rec["agent_id"] = it->second;
          roster.OnTransportLost(it->second, in.t_s, &events);
        }
      } else if (in.rejected) {
        rec["kind"] = "rejected";
        rec["why"] = in.sample;
      } else {
        rec["kind"] = "sample";
        rec["sample"] = std::move(in.sample);
        if (in.state) {
          writer_agent[in.writer] = in.state->agent_id;
          roster.OnState(*in.state, in.t_s, &events);
          tracker.OnState(*in.state);
        }
        if (in.coverage) tracker.OnCoverage(*in.coverage);
        if (in.rescue) {
          tracker.OnRescue(*in.rescue);
          const auto& task = tracker.tasks().at(in.rescue->task_id);
          if (task.status == swarm::types::RescueStatus::kDelivered &&
              delivered_tasks.insert(task.task_id).second) {
            spdlog::info("t={:.1f} s rescue task {} delivered by agent {}", task.mission_time_s,
                         task.task_id, task.rescuer_id);
          }
        }
        if (in.event && in.event->severity != swarm::types::Severity::kInfo) {
          spdlog::warn("t={:.1f} s agent {}: {}", in.event->mission_time_s, in.event->source_id,
                       in.event->text);
        }
        if (in.detection) {
          const bool fresh = tracker.OnDetection(*in.detection);
          // Every copy that counts is acknowledged, so a lost acknowledgement is made good.
          if (tracker.detections().count(in.detection->detection_id)) {
            swarm::types::DetectionAck ack;
            ack.detection_id = in.detection->detection_id;
            ack.acker_id = swarm::types::kNoAgent;
            ack.mission_time_s = clock.Now();
            ack_w->Write(ack);
          }
          if (fresh) {
            spdlog::info(
                "t={:.1f} s survivor report {:#x} from agent {} (relay {}) at ({:.0f}, "
                "{:.0f}): {} distinct survivor(s) reported",
                in.detection->mission_time_s, in.detection->detection_id, in.detection->reporter_id,
                in.detection->relay_id, in.detection->p_W.x(), in.detection->p_W.y(),
                tracker.SurvivorsReported());
          }
          rec["fresh"] = fresh;
        }
      }
      log << rec.dump() << "\n";
    }
    roster.Tick(now, &events);
    for (const auto& e : events) {
      const json rec = {{"t_s", e.time_s - t0},
                        {"kind", "member"},
                        {"event", swarm::coordination::ToString(e.kind)},
                        {"agent_id", e.id}};
      member_events.push_back(rec);
      log << rec.dump() << "\n";
      using Kind = swarm::coordination::MemberEvent::Kind;
      if (e.kind == Kind::kLost || e.kind == Kind::kFailed) tracker.SetGone(e.id, true);
      if (e.kind == Kind::kRejoined || e.kind == Kind::kRestarted) tracker.SetGone(e.id, false);
      spdlog::info("agent {} {}", e.id, swarm::coordination::ToString(e.kind));
    }
    log.flush();
    if (!o.quiet && now >= next_roster_s) {
      std::cout << roster.Render(now, now - t0) << std::flush;
      std::printf(
          "mission t=%6.1f s  coverage %5.1f %%  survivors reported %d/%zu, rescued %d  "
          "agents alive %d/%zu  leader %u term %u\n",
          std::max(0.0, clock.Now()), 100.0 * tracker.coverage(), tracker.SurvivorsReported(),
          scenario.survivors.size(), tracker.SurvivorsRescued(), tracker.AgentsAlive(),
          scenario.agents.size(), tracker.leader(), tracker.term());
      std::fflush(stdout);
      next_roster_s += o.roster_period_s;
    }
    if (until && roster.Holds(*until, now - t0, tracker.MissionComplete())) {
      reason = "until";
      break;
    }
    if (o.timeout_s > 0.0 && now - t0 >= o.timeout_s) {
      reason = "timeout";
      break;
    }
    if (app::StopRequested()) break;
    app::SleepUntil(now + 0.02);
  }

  const double end = app::MonotonicNowS();
  std::cout << roster.Render(end, end - t0, "final roster");
  const json summary = {{"scenario", scenario.name},
                        {"source", scenario.source},
                        {"reason", reason},
                        {"until", o.until},
                        {"until_met", reason == "until"},
                        {"elapsed_s", end - t0},
                        {"expected_agents", roster.expected()},
                        {"discovered_agents", roster.discovered()},
                        {"lost_agents", roster.lost()},
                        {"agents", roster.ToJson(end)},
                        {"member_events", member_events},
                        {"readers", listeners.Counters()},
                        {"mission", swarm::gs::MissionJson(scenario, tracker, clock.Now())},
                        {"run_log", log_path}};
  std::ofstream(o.run_dir + "/summary.json") << summary.dump(2) << "\n";
  log << json{{"t_s", end - t0}, {"kind", "stop"}, {"reason", reason}}.dump() << "\n";
  log.flush();
  if (!o.no_report) {
    const std::string report = o.run_dir + "/report.html";
    if (swarm::gs::WriteReport(scenario, tracker, log_path, summary, report, &error)) {
      std::cout << "report: " << report << std::endl;
    } else {
      std::cerr << "report not written: " << error << "\n";
    }
  }
  // The terminal gets the headline figures; summary.json has everything.
  json brief = summary;
  brief.erase("member_events");
  brief.erase("readers");
  brief["mission"].erase("detections");
  brief["mission"].erase("rescue_tasks");
  json statuses = json::object();
  for (const auto& a : summary["agents"])
    statuses[std::to_string(a["id"].get<int>())] = a["status"];
  brief["agents"] = statuses;
  brief["summary_file"] = o.run_dir + "/summary.json";
  std::cout << brief.dump(1) << std::endl;
  return reason == "timeout" ? app::kExitCondition : app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  app::InstallStopSignals();
  CLI::App cli{"swarmsar ground station (headless): live roster, run log, summary"};
  Options o;
  cli.add_option("--scenario", o.scenario, "scenario file (YAML)")->required();
  cli.add_option("--until", o.until,
                 "exit when all clauses hold: all-discovered, discovered>=N, lost>=N, "
                 "elapsed>=SECONDS (comma-separated)");
  cli.add_option("--timeout", o.timeout_s, "give up after SECONDS (exit code 3)")
      ->check(CLI::NonNegativeNumber);
  cli.add_option("--run-dir", o.run_dir, "where gs_log.jsonl, summary.json and report.html go");
  cli.add_option("--epoch-unix-ns", o.epoch_unix_ns,
                 "wall-clock instant of mission time 0 (default: now)");
  cli.add_flag("--no-report", o.no_report, "do not write report.html");
  cli.add_option("--replay", o.replay,
                 "replay a recorded gs_log.jsonl: rebuild summary.json and report.html in "
                 "--run-dir (default: a replay/ directory beside the log)");
  cli.add_option("--time-scale", o.time_scale,
                 "mission seconds per wall second (default: the scenario's)")
      ->check(CLI::Range(0.01, 1000.0));
  cli.add_option("--roster-period", o.roster_period_s, "seconds between roster prints")
      ->check(CLI::Range(0.05, 3600.0));
  cli.add_flag("--quiet", o.quiet, "print only the final roster and summary");
  app::AddDdsOptions(&cli, &o.dds);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : app::kExitUsage;
  }
  spdlog::set_pattern("%H:%M:%S.%e [gs] %^%l%$ %v");
  return Run(o);
}
