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

#include "command_bus.hpp"
#include "console_model.hpp"
#include "console_ui.hpp"
#include "listeners.hpp"
#include "replay.hpp"
#include "report.hpp"
#include "roster.hpp"
#include "scripted.hpp"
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
using swarm::gs::CommandBus;
using swarm::gs::Incoming;
using swarm::gs::Listeners;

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

// Before a mission is declared complete: the detection writers matched have not changed for
// this long, nor has the ground station been up for less (wall s).
constexpr double kHistorySettleS = 1.0;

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

// Replays a recorded run log: the mission's account rebuilt from it, summary and report
// written anew into the run directory (never over the recorded ones). In the console it plays
// at --replay-speed (the recorded pace times the speed); headless, at once.
int Replay(const Options& o, const swarm::mission::Scenario& scenario) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path log_path(o.replay);
  if (!fs::is_regular_file(log_path, ec)) {
    std::cerr << o.replay << ": --replay: no such run log\n";
    return app::kExitUsage;
  }
  const std::string dir =
      o.run_dir.empty() ? (log_path.parent_path() / "replay").string() : o.run_dir;
  if (fs::exists(dir, ec) && fs::equivalent(dir, log_path.parent_path(), ec)) {
    std::cerr << dir << ": --run-dir: the recorded run's own directory; replay writes elsewhere\n";
    return app::kExitUsage;
  }
  std::string error;
  gs::RunLogReader reader;
  if (!app::MakeDirs(dir, &error) || !reader.Open(o.replay, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  swarm::coordination::MembershipParams mp;  // as live, from the scenario's state rate
  {
    comms::NodeConfig config;
    if (app::MakeNodeConfig(o.dds, scenario, "replay", comms::kGroundStationParticipant, &config,
                            &error)) {
      mp.suspect_after_s = config.timing.state_lease_s();
      mp.lost_after_s = app::MemberLostAfterS(config);
    }
  }
  gs::ConsoleModel model(scenario, mp, o.command_timeout_s);
  std::size_t used = 0, records = 0;
  double end_s = 0.0;
  auto write_outputs = [&](bool quiet) {
    const json summary = {{"scenario", scenario.name},
                          {"source", scenario.source},
                          {"reason", "replay"},
                          {"replay_of", o.replay},
                          {"log_lines", reader.lines()},
                          {"records_used", used},
                          {"records_unreadable", reader.unreadable()},
                          {"rejected_samples", model.rejected()},
                          {"mission", gs::MissionJson(scenario, model.tracker(), end_s)}};
    std::ofstream(dir + "/summary.json") << summary.dump(2) << "\n";
    const std::string report = dir + "/report.html";
    std::string err;
    if (!gs::WriteReport(scenario, model.tracker(), o.replay, summary, report, &err)) {
      if (!quiet) std::cerr << "report not written: " << err << "\n";
      return std::string("report not written: ") + err;
    }
    return report;
  };
  auto feed = [&](const json& rec) {
    ++records;
    if (gs::FeedRecord(rec, &model)) {
      ++used;
      end_s = std::max(end_s, model.tracker().last_time_s());
    }
  };
  if (!UseConsole(o)) {
    json rec;
    while (reader.Next(&rec)) feed(rec);
    const std::string report = write_outputs(false);
    std::cout << "replayed " << used << " records of " << reader.lines() << " lines ("
              << reader.unreadable() << " unreadable); mission "
              << (model.tracker().MissionComplete() ? "complete" : "not complete")
              << "; report: " << report << std::endl;
    return app::kExitOk;
  }

  LogToFile(dir + "/gs_console.log");
  gs::ConsoleUi ui;
  gs::UiStatus status;
  status.replay = true;
  status.started = true;
  double speed = o.replay_speed;
  bool paused = false, finished = false;
  double replay_t = 0.0;  // recorded console time reached
  double last_wall = app::MonotonicNowS(), next_draw = 0.0;
  json next;
  bool have_next = reader.Next(&next);
  if (have_next) replay_t = next["t_s"].get<double>();
  while (!app::StopRequested()) {
    const double wall = app::MonotonicNowS();
    if (!paused && !finished) replay_t += (wall - last_wall) * speed;
    last_wall = wall;
    while (have_next && next["t_s"].get<double>() <= replay_t) {
      feed(next);
      have_next = reader.Next(&next);
    }
    if (!have_next && !finished) {
      finished = true;
      status.banner = "replay finished; report: " + write_outputs(true);
    }
    char src[64];
    std::snprintf(src, sizeof(src), "REPLAY x%g%s", speed, paused ? " (paused)" : "");
    status.source = src;
    bool quit = false;
    for (const auto& a : ui.PollKeys(model, status)) {
      using K = gs::OperatorAction::Kind;
      if (a.kind == K::kQuit) quit = true;
      if (a.kind == K::kReplayPause) paused = !paused;
      if (a.kind == K::kReplaySpeed) speed = std::clamp(speed * a.factor, 0.125, 1024.0);
      next_draw = 0.0;
    }
    if (quit) break;
    if (wall >= next_draw) {
      ui.Draw(model, replay_t, status);
      next_draw = wall + 0.2;
    }
    app::SleepUntil(wall + 0.02);
  }
  if (!finished) write_outputs(true);
  return app::kExitOk;
}

int Run(Options o) {
  auto scenario = std::make_unique<swarm::mission::Scenario>();
  if (!app::LoadScenarioOrReport(o.scenario, scenario.get())) return app::kExitUsage;
  if (o.time_scale > 0.0) scenario->time_scale = o.time_scale;
  if (!o.replay.empty()) return Replay(o, *scenario);
  std::string error;
  std::optional<std::vector<gs::UntilClause>> until;
  std::string until_text = o.until;
  if (until_text.empty() && o.headless) until_text = "mission-complete";
  if (!until_text.empty()) {
    until = gs::ParseUntil(until_text, &error);
    if (!until) {
      std::cerr << error << "\n";
      return app::kExitUsage;
    }
  }
  std::vector<gs::ScriptedCommand> scripted;
  for (const std::string& text : o.command_at) {
    const auto c = gs::ParseScriptedCommand(text, &error);
    if (!c) {
      std::cerr << error << "\n";
      return app::kExitUsage;
    }
    if (c->target != types::kNoAgent && scenario->FindAgent(c->target) == nullptr) {
      std::cerr << o.scenario << ": agents: no agent with id " << c->target << " (--command-at "
                << text << ")\n";
      return app::kExitUsage;
    }
    scripted.push_back(*c);
  }
  comms::NodeConfig config;
  if (!app::MakeNodeConfig(o.dds, *scenario, "ground_station", comms::kGroundStationParticipant,
                           &config, &error)) {
    std::cerr << error << "\n";
    return app::kExitUsage;
  }
  if (o.run_dir.empty()) {
    o.run_dir = app::DefaultRunDir(scenario->name);
    std::cerr << "ground station: recording the run in " << o.run_dir << "\n";
  }
  // What a ground station recorded is never written over: a directory that holds another
  // run's log is refused, unless --resume says this is that run, carried on.
  {
    std::error_code ec;
    const std::string recorded = o.run_dir + "/gs_log.jsonl";
    if (!o.resume && std::filesystem::exists(recorded, ec)) {
      std::cerr << recorded << ": --run-dir: holds an earlier run's log; choose another "
                << "directory, or --resume to carry that run on (nothing was changed)\n";
      return app::kExitUsage;
    }
  }
  if (!app::MakeDirs(o.run_dir, &error)) {
    std::cerr << error << "\n";
    return app::kExitUsage;
  }
  const std::string log_path = o.run_dir + "/gs_log.jsonl";
  std::ofstream log(log_path, std::ios::app);
  if (!log) {
    std::cerr << log_path << ": cannot open the run log for writing\n";
    return app::kExitFailure;
  }
  const bool console = UseConsole(o);
  if (console) LogToFile(o.run_dir + "/gs_console.log");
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
  mp.lost_after_s = app::MemberLostAfterS(config);
  auto model = std::make_unique<gs::ConsoleModel>(*scenario, mp, o.command_timeout_s);
  auto ack_w = comms::Writer<topics::DetectionAckTopic>::Create(node.get(), &error);
  CommandBus bus(node.get(), &log, t0, o.allow_faults || scenario->fault_injection, &error);
  if (!ack_w || !bus.ok()) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  app::MissionClock clock{o.epoch_unix_ns != 0 ? o.epoch_unix_ns : app::WallNowNs(),
                          scenario->time_scale};
  bool start_sent = false;
  std::map<comms::WriterKey, types::AgentId> writer_agent;
  swarm::coordination::ClaimScreen screen;  // what no honest agent says, across samples
  comms::NewIdQuota detection_quota;        // how fast one writer may report new survivors
  json member_events = json::array();

  log << json{{"t_s", 0.0},
              {"kind", "start"},
              {"scenario", scenario->name},
              {"source", scenario->source},
              {"domain", config.domain_id},
              {"transport", comms::ToString(config.transport)},
              {"resumed", o.resume},
              {"unix_ns", app::WallNowNs()}}
             .dump()
      << "\n";
  std::unique_ptr<gs::ConsoleUi> ui;
  if (console) ui = std::make_unique<gs::ConsoleUi>();
  gs::UiStatus status;
  status.faults_allowed = (o.allow_faults || scenario->fault_injection) && bus.faults_permitted();
  double next_roster_s = t0 + o.roster_period_s, next_draw_s = t0;
  std::string reason = "signal";
  std::string report_path;
  bool reported_complete = false;
  int detection_writers = 0;
  double writers_changed_s = 0.0;
  std::set<std::uint32_t> delivered_tasks;
  auto write_report = [&](const json& summary) {
    const std::string report = o.run_dir + "/report.html";
    std::string err;
    if (!gs::WriteReport(*scenario, model->tracker(), log_path, summary, report, &err)) {
      spdlog::error("report not written: {}", err);
      return std::string();
    }
    return report;
  };
  auto summary_json = [&](const std::string& why, double end) {
    return json{{"scenario", scenario->name},
                {"source", scenario->source},
                {"reason", why},
                {"until", until_text},
                {"until_met", why == "until"},
                {"elapsed_s", end - t0},
                {"expected_agents", model->roster().expected()},
                {"discovered_agents", model->roster().discovered()},
                {"lost_agents", model->roster().lost()},
                {"agents", model->roster().ToJson(end)},
                {"member_events", member_events},
                {"readers", listeners.Counters()},
                {"rejected_samples", model->rejected()},
                {"mission", gs::MissionJson(*scenario, model->tracker(), clock.Now())},
                {"run_log", log_path}};
  };
  // An operator's action, carried out.
  auto act = [&](const gs::OperatorAction& a, double now) {
    using K = gs::OperatorAction::Kind;
    switch (a.kind) {
      case K::kQuit:
        reason = "operator";
        return false;
      case K::kCommand: {
        types::MissionCommand c;
        c.kind = a.command;
        c.region = a.region;
        std::vector<types::AgentId> expect = a.targets;
        if (a.command == types::CommandKind::kStart) {
          clock = {app::WallNowNs() + 2'000'000'000LL, scenario->time_scale};
          c.epoch_unix_ns = clock.epoch_unix_ns;
          c.time_scale = clock.time_scale;
          start_sent = true;
          for (const auto& s : scenario->agents) expect.push_back(s.id);
        } else if (expect.empty()) {
          expect = model->LiveAgents();
        }
        bus.Send(c, a.targets, a.label, expect, model.get(), now);
        return true;
      }
      case K::kFault:
        bus.SendFault(a.fault, a.label, model.get(), now);
        return true;
      case K::kLoadScenario: {
        try {
          auto loaded =
              std::make_unique<swarm::mission::Scenario>(swarm::mission::LoadScenarioFile(a.path));
          std::string what = a.path + ": valid: " + loaded->name + ", " +
                             std::to_string(loaded->agents.size()) + " agents, strategy " +
                             swarm::mission::ToString(loaded->strategy);
          bool same_agents = loaded->agents.size() == scenario->agents.size();
          for (size_t k = 0; same_agents && k < loaded->agents.size(); ++k) {
            same_agents = loaded->agents[k].id == scenario->agents[k].id &&
                          loaded->agents[k].role == scenario->agents[k].role;
          }
          if (status.started) {
            ui->Notice(what + "; not adopted: the mission is running");
          } else if (!same_agents) {
            ui->Notice(what + "; not adopted: its agents differ from the swarm's");
          } else {
            if (o.time_scale > 0.0) loaded->time_scale = o.time_scale;
            model.reset();
            scenario = std::move(loaded);
            model = std::make_unique<gs::ConsoleModel>(*scenario, mp, o.command_timeout_s);
            status.faults_allowed =
                (o.allow_faults || scenario->fault_injection) && bus.faults_permitted();
            clock.time_scale = scenario->time_scale;
            ui->Notice(what + "; adopted");
          }
          spdlog::info("{}", what);
        } catch (const swarm::mission::ScenarioError& e) {
          ui->Notice(a.path + ": " + (e.problems().empty() ? "invalid" : e.problems().front()) +
                     (e.problems().size() > 1
                          ? " (+" + std::to_string(e.problems().size() - 1) + " more)"
                          : ""));
        }
        return true;
      }
      case K::kReplaySpeed:
      case K::kReplayPause:
        return true;
    }
    return true;
  };

  while (true) {
    const double now = app::MonotonicNowS();
    listeners.PollSilence();
    for (const std::string& who : node->TakeAuthenticationFailures()) {
      const std::string why = "participant " + who +
                              " failed to authenticate (another CA, or an identity revoked or "
                              "expired)";
      spdlog::warn("{}", why);
      model->OnRejected("authentication", why, now);
    }
    for (Incoming& in : inbox.Drain()) {
      json rec = {
          {"t_s", in.t_s - t0}, {"topic", in.topic}, {"writer", comms::ToString(in.writer)}};
      // States and election messages whose terms go back or jump out of reach are rejected
      // like invalid samples.
      std::optional<std::string> disbelieved;
      if (in.state && in.state->scenario_digest != scenario->digest) {
        // An agent started with another scenario file: not this mission's. Said once an agent.
        disbelieved = "agent " + std::to_string(in.state->agent_id) +
                      " flies another scenario (digest " +
                      app::DigestHex(in.state->scenario_digest) + ", the ground station's " +
                      app::DigestHex(scenario->digest) + ")";
        model->OnScenarioMismatch(in.state->agent_id, *disbelieved, in.t_s);
      } else if (in.state) {
        disbelieved = screen.Check(*in.state, in.writer);
      }
      if (in.detection && !detection_quota.Admit(in.writer, in.detection->detection_id, in.t_s)) {
        disbelieved = detection_quota.Refusal();
      }
      if (in.election) disbelieved = screen.Check(*in.election, in.writer);
      if (disbelieved) {
        in.rejected = true;
        in.sample = *disbelieved;
      }
      if (in.writer_lost) {
        rec["kind"] = "writer_lost";
        const auto it = writer_agent.find(in.writer);
        if (it != writer_agent.end()) {
          rec["agent_id"] = it->second;
          model->OnTransportLost(it->second, in.t_s);
        }
      } else if (in.rejected) {
        rec["kind"] = "rejected";
        rec["why"] = in.sample;
        model->OnRejected(in.topic, in.sample.is_string() ? in.sample.get<std::string>() : "?",
                          in.t_s);
      } else {
        rec["kind"] = "sample";
        rec["sample"] = std::move(in.sample);
        if (in.state) {
          writer_agent[in.writer] = in.state->agent_id;
          model->OnState(*in.state, in.t_s);
        }
        if (in.coverage) model->OnCoverage(*in.coverage, in.t_s);
        if (in.rescue) {
          model->OnRescue(*in.rescue, in.t_s);
          const auto& task = model->tracker().tasks().at(in.rescue->task_id);
          if (task.status == types::RescueStatus::kDelivered &&
              delivered_tasks.insert(task.task_id).second) {
            spdlog::info("t={:.1f} s rescue task {} delivered by agent {}", task.mission_time_s,
                         task.task_id, task.rescuer_id);
          }
        }
        if (in.event) {
          model->OnEvent(*in.event, in.t_s);
          if (in.event->severity != types::Severity::kInfo) {
            spdlog::warn("t={:.1f} s agent {}: {}", in.event->mission_time_s, in.event->source_id,
                         in.event->text);
          }
        }
        if (in.command_ack) model->OnCommandAck(*in.command_ack, in.t_s);
        if (in.detection) {
          const bool fresh = model->OnDetection(*in.detection, in.t_s);
          // Every copy that counts is acknowledged, so a lost acknowledgement is made good.
          if (model->tracker().detections().count(in.detection->detection_id)) {
            types::DetectionAck ack;
            ack.detection_id = in.detection->detection_id;
            ack.acker_id = types::kNoAgent;
            ack.mission_time_s = clock.Now();
            ack_w->Write(ack);
          }
          if (fresh) {
            spdlog::info(
                "t={:.1f} s survivor report {:#x} from agent {} (relay {}) at ({:.0f}, "
                "{:.0f}): {} distinct survivor(s) reported",
                in.detection->mission_time_s, in.detection->detection_id, in.detection->reporter_id,
                in.detection->relay_id, in.detection->p_W.x(), in.detection->p_W.y(),
                model->tracker().SurvivorsReported());
          }
          rec["fresh"] = fresh;
        }
      }
      log << rec.dump() << "\n";
    }
    for (const auto& e : model->Tick(now)) {
      const json rec = {{"t_s", e.time_s - t0},
                        {"kind", "member"},
                        {"event", swarm::coordination::ToString(e.kind)},
                        {"agent_id", e.id}};
      member_events.push_back(rec);
      log << rec.dump() << "\n";
      spdlog::info("agent {} {}", e.id, swarm::coordination::ToString(e.kind));
    }
    // Agents waiting on the ground (--wait-start) are started by this ground station once it
    // has discovered every one: how a swarm spread over hosts starts without a shared epoch
    // given to each by hand.
    if (o.start_when_discovered && !start_sent && o.epoch_unix_ns == 0 &&
        model->roster().discovered() >= model->roster().expected()) {
      gs::OperatorAction start;
      start.command = types::CommandKind::kStart;
      start.label = "start (every agent discovered)";
      spdlog::info("all {} agents discovered: starting the mission", model->roster().expected());
      act(start, now);
    }
    for (gs::ScriptedCommand& c : scripted) {
      if (c.sent || model->mission_time_s() < c.at_mission_s) continue;
      c.sent = true;
      gs::OperatorAction a;
      a.command = c.kind;
      if (c.target != types::kNoAgent) a.targets = {c.target};
      a.label = std::string(types::ToString(c.kind)) + " " +
                (c.target == types::kNoAgent ? "all" : std::to_string(c.target)) + " (scripted)";
      spdlog::info("t={:.1f} s scripted command: {}", model->mission_time_s(), a.label);
      act(a, now);
    }
    bus.Tick(*model, now);
    log.flush();
    status.started = o.epoch_unix_ns != 0 || start_sent || model->mission_time_s() > 0.0;
    // A ground station (re)started late hears the reports made before it through the
    // detection writers' transient-local history. It declares nothing complete before it has
    // matched every live agent's writer and given the history a moment to arrive: otherwise a
    // restart after the last report ends the mission a report short.
    const int writers = listeners.DetectionWriters();
    if (writers != detection_writers) {
      detection_writers = writers;
      writers_changed_s = now;
    }
    const bool history_heard = writers >= model->tracker().AgentsAlive() &&
                               now - writers_changed_s >= kHistorySettleS &&
                               now - t0 >= kHistorySettleS;
    // An agent its state reader reported silent for a lease may only be slow (a loaded host, a
    // flood on the link): the mission does not end on it until the loss is settled.
    const bool complete = model->tracker().MissionComplete() && history_heard &&
                          model->roster().membership().LossesSettled(now);
    if (complete && !reported_complete) {
      reported_complete = true;
      spdlog::info("mission complete at {:.1f} s", model->mission_time_s());
      if (console && !o.no_report) {
        report_path = write_report(summary_json("mission-complete", now));
        status.banner = "MISSION COMPLETE at " +
                        std::to_string(std::lround(model->mission_time_s())) +
                        " s; report: " + report_path + "  (q quits)";
      }
    }
    if (console) {
      bool keep = true;
      for (const auto& a : ui->PollKeys(*model, status)) {
        keep = act(a, now) && keep;
        next_draw_s = now;
      }
      if (!keep) break;
      if (now >= next_draw_s) {  // at most 5 Hz
        ui->Draw(*model, now, status);
        next_draw_s = now + 0.2;
      }
    } else if (!o.quiet && now >= next_roster_s) {
      const auto& tr = model->tracker();
      std::cout << model->roster().Render(now, now - t0) << std::flush;
      std::printf(
          "mission t=%6.1f s  coverage %5.1f %%  survivors reported %d/%zu, rescued %d  "
          "agents alive %d/%zu  leader %u term %u  rejected %llu\n",
          std::max(0.0, clock.Now()), 100.0 * tr.coverage(), tr.SurvivorsReported(),
          scenario->survivors.size(), tr.SurvivorsRescued(), tr.AgentsAlive(),
          scenario->agents.size(), tr.leader(), tr.term(),
          static_cast<unsigned long long>(model->RejectedTotal()));
      std::fflush(stdout);
      next_roster_s += o.roster_period_s;
    }
    if (until && model->roster().Holds(*until, now - t0, complete)) {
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
  ui.reset();  // the terminal back to the shell before the summary

  const double end = app::MonotonicNowS();
  std::cout << model->roster().Render(end, end - t0, "final roster");
  const json summary = summary_json(reason, end);
  std::ofstream(o.run_dir + "/summary.json") << summary.dump(2) << "\n";
  log << json{{"t_s", end - t0}, {"kind", "stop"}, {"reason", reason}}.dump() << "\n";
  log.flush();
  if (!o.no_report) {
    report_path = write_report(summary);
    if (!report_path.empty()) std::cout << "report: " << report_path << std::endl;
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
  // Waiting for the mission's end, the exit status is its verdict (0 only when complete).
  const bool judged =
      until && std::any_of(until->begin(), until->end(), [](const gs::UntilClause& c) {
        return c.kind == gs::UntilClause::Kind::kMissionComplete;
      });
  int code = reason == "timeout" ? app::kExitCondition : app::kExitOk;
  if (judged && reason == "until") {
    code = swarm::ledger::ExitCode(
        swarm::ledger::Judge(*scenario, model->tracker(),
                             {model->tracker().MissionComplete(), clock.Now(), true})
            .outcome);
  }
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
      ->check(CLI::Range(0.01, 1000.0));
  cli.add_option("--roster-period", o.roster_period_s, "headless: seconds between roster prints")
      ->check(CLI::Range(0.05, 3600.0));
  cli.add_flag("--quiet", o.quiet, "headless: print only the final roster and summary");
  app::AddDdsOptions(&cli, &o.dds);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : app::kExitUsage;
  }
  if (o.headless && o.console) {
    std::cerr << "--headless and --console exclude each other\n";
    return app::kExitUsage;
  }
  spdlog::set_pattern("%H:%M:%S.%e [gs] %^%l%$ %v");
  return Run(o);
}
