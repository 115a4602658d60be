// The live ground station's run loop: see station.hpp.
#include "station.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <spdlog/spdlog.h>

#include "report.hpp"
#include "swarm/app/json.hpp"
#include "swarm/ledger/verdict.hpp"

namespace swarm::gs {
namespace {

using nlohmann::json;
namespace topics = comms::topics;

// Before a mission is declared complete: the detection writers matched have not changed for
// this long, nor has the ground station been up for less (wall s).
constexpr double kHistorySettleS = 1.0;

}  // namespace

Station::Station(StationOptions options, std::unique_ptr<mission::Scenario> scenario)
    : o_(std::move(options)), scenario_(std::move(scenario)) {}

std::unique_ptr<Station> Station::Init(StationOptions options,
                                       std::unique_ptr<mission::Scenario> scenario,
                                       std::string* error,
                                       int* exit_code) {
  std::unique_ptr<Station> s(new Station(std::move(options), std::move(scenario)));
  if (!s->Open(error, exit_code)) return nullptr;
  return s;
}

bool Station::Open(std::string* error, int* exit_code) {
  *exit_code = app::kExitFailure;
  log_path_ = o_.run_dir + "/gs_log.jsonl";
  log_.open(log_path_, std::ios::app);
  if (!log_) {
    *error = log_path_ + ": cannot open the run log for writing";
    return false;
  }
  t0_ = app::MonotonicNowS();
  node_ = comms::Node::Create(o_.node, error);
  if (!node_) return false;
  listeners_ = std::make_unique<Listeners>(node_.get(), &inbox_);
  if (!listeners_->Start(error)) return false;
  membership_.suspect_after_s = o_.node.timing.state_lease_s();
  membership_.lost_after_s = app::MemberLostAfterS(o_.node);
  model_ = std::make_unique<ConsoleModel>(*scenario_, membership_, o_.command_timeout_s);
  ack_w_ = comms::Writer<topics::DetectionAckTopic>::Create(node_.get(), error);
  bus_ = std::make_unique<CommandBus>(node_.get(), &log_, t0_,
                                      o_.allow_faults || scenario_->fault_injection, error);
  if (!ack_w_ || !bus_->ok()) return false;
  clock_ = {o_.epoch_unix_ns != 0 ? o_.epoch_unix_ns : app::WallNowNs(), scenario_->time_scale};
  log_ << json{{"t_s", 0.0},
               {"kind", "start"},
               {"scenario", scenario_->name},
               {"source", scenario_->source},
               {"domain", o_.node.domain_id},
               {"transport", comms::ToString(o_.node.transport)},
               {"resumed", o_.resume},
               {"unix_ns", app::WallNowNs()}}
              .dump()
       << "\n";
  if (o_.console) ui_ = std::make_unique<ConsoleUi>();
  status_.faults_allowed = FaultsAllowed();
  next_roster_s_ = t0_ + o_.roster_period_s;
  next_draw_s_ = t0_;
  return true;
}

bool Station::FaultsAllowed() const {
  return (o_.allow_faults || scenario_->fault_injection) && bus_->faults_permitted();
}

bool Station::Step(double now) {
  listeners_->PollSilence();
  for (const std::string& who : node_->TakeAuthenticationFailures()) {
    const std::string why = "participant " + who +
                            " failed to authenticate (another CA, or an identity revoked or "
                            "expired)";
    spdlog::warn("{}", why);
    model_->OnRejected("authentication", why, now);
  }
  for (Incoming& in : inbox_.Drain()) Record(in);
  LogMemberEvents(now);
  SendDue(now);
  bus_->Tick(*model_, now);
  log_.flush();
  status_.started = o_.epoch_unix_ns != 0 || start_sent_ || model_->mission_time_s() > 0.0;
  const bool complete = Complete(now);
  if (!Face(now)) return false;
  if (o_.until && model_->roster().Holds(*o_.until, now - t0_, complete)) {
    reason_ = "until";
    return false;
  }
  if (o_.timeout_s > 0.0 && now - t0_ >= o_.timeout_s) {
    reason_ = "timeout";
    return false;
  }
  return !app::StopRequested();
}

// States and election messages whose terms go back or jump out of reach, reports beyond a
// writer's quota of new ids, and states of another scenario are rejected like invalid samples.
std::optional<std::string> Station::Disbelieved(const Incoming& in) {
  std::optional<std::string> why;
  if (in.state && in.state->scenario_digest != scenario_->digest) {
    // An agent started with another scenario file: not this mission's. Said once an agent.
    why = "agent " + std::to_string(in.state->agent_id) + " flies another scenario (digest " +
          app::DigestHex(in.state->scenario_digest) + ", the ground station's " +
          app::DigestHex(scenario_->digest) + ")";
    model_->OnScenarioMismatch(in.state->agent_id, *why, in.t_s);
  } else if (in.state) {
    why = screen_.Check(*in.state, in.writer);
  }
  if (in.detection && !detection_quota_.Admit(in.writer, in.detection->detection_id, in.t_s)) {
    why = detection_quota_.Refusal();
  }
  if (in.election) why = screen_.Check(*in.election, in.writer);
  return why;
}

// One thing heard: screened, taken into the model, and written to the run log.
void Station::Record(Incoming& in) {
  json rec = {{"t_s", in.t_s - t0_}, {"topic", in.topic}, {"writer", comms::ToString(in.writer)}};
  if (auto why = Disbelieved(in)) {
    in.rejected = true;
    in.sample = *why;
  }
  if (in.writer_lost) {
    rec["kind"] = "writer_lost";
    const auto it = writer_agent_.find(in.writer);
    if (it != writer_agent_.end()) {
      rec["agent_id"] = it->second;
      model_->OnTransportLost(it->second, in.t_s);
    }
  } else if (in.rejected) {
    rec["kind"] = "rejected";
    rec["why"] = in.sample;
    model_->OnRejected(in.topic, in.sample.is_string() ? in.sample.get<std::string>() : "?",
                       in.t_s);
  } else {
    Take(in, &rec);
  }
  log_ << rec.dump() << "\n";
}

// An accepted sample, into the model.
void Station::Take(Incoming& in, json* rec) {
  (*rec)["kind"] = "sample";
  (*rec)["sample"] = std::move(in.sample);
  if (in.state) {
    writer_agent_[in.writer] = in.state->agent_id;
    model_->OnState(*in.state, in.t_s);
  }
  if (in.coverage) model_->OnCoverage(*in.coverage, in.t_s);
  if (in.rescue) {
    model_->OnRescue(*in.rescue, in.t_s);
    const auto& task = model_->tracker().tasks().at(in.rescue->task_id);
    if (task.status == types::RescueStatus::kDelivered &&
        delivered_tasks_.insert(task.task_id).second) {
      spdlog::info("t={:.1f} s rescue task {} delivered by agent {}", task.mission_time_s,
                   task.task_id, task.rescuer_id);
    }
  }
  if (in.event) {
    model_->OnEvent(*in.event, in.t_s);
    if (in.event->severity != types::Severity::kInfo) {
      spdlog::warn("t={:.1f} s agent {}: {}", in.event->mission_time_s, in.event->source_id,
                   in.event->text);
    }
  }
  if (in.command_ack) model_->OnCommandAck(*in.command_ack, in.t_s);
  if (in.detection) TakeDetection(*in.detection, in.t_s, rec);
}

void Station::TakeDetection(const types::Detection& d, double t_s, json* rec) {
  const bool fresh = model_->OnDetection(d, t_s);
  // Every copy that counts is acknowledged, so a lost acknowledgement is made good.
  if (model_->tracker().detections().count(d.detection_id)) {
    types::DetectionAck ack;
    ack.detection_id = d.detection_id;
    ack.acker_id = types::kNoAgent;
    ack.mission_time_s = clock_.Now();
    ack_w_->Write(ack);
  }
  if (fresh) {
    spdlog::info(
        "t={:.1f} s survivor report {:#x} from agent {} (relay {}) at ({:.0f}, {:.0f}): {} "
        "distinct survivor(s) reported",
        d.mission_time_s, d.detection_id, d.reporter_id, d.relay_id, d.p_W.x(), d.p_W.y(),
        model_->tracker().SurvivorsReported());
  }
  (*rec)["fresh"] = fresh;
}

void Station::LogMemberEvents(double now) {
  for (const auto& e : model_->Tick(now)) {
    const json rec = {{"t_s", e.time_s - t0_},
                      {"kind", "member"},
                      {"event", coordination::ToString(e.kind)},
                      {"agent_id", e.id}};
    member_events_.push_back(rec);
    log_ << rec.dump() << "\n";
    spdlog::info("agent {} {}", e.id, coordination::ToString(e.kind));
  }
}

// The start once every agent is discovered (--start-when-discovered), and scripted commands.
void Station::SendDue(double now) {
  // Agents waiting on the ground (--wait-start) are started by this ground station once it
  // has discovered every one: how a swarm spread over hosts starts without a shared epoch
  // given to each by hand.
  if (o_.start_when_discovered && !start_sent_ && o_.epoch_unix_ns == 0 &&
      model_->roster().discovered() >= model_->roster().expected()) {
    OperatorAction start;
    start.command = types::CommandKind::kStart;
    start.label = "start (every agent discovered)";
    spdlog::info("all {} agents discovered: starting the mission", model_->roster().expected());
    Act(start, now);
  }
  for (ScriptedCommand& c : o_.scripted) {
    if (c.sent || model_->mission_time_s() < c.at_mission_s) continue;
    c.sent = true;
    OperatorAction a;
    a.command = c.kind;
    if (c.target != types::kNoAgent) a.targets = {c.target};
    a.label = std::string(types::ToString(c.kind)) + " " +
              (c.target == types::kNoAgent ? "all" : std::to_string(c.target)) + " (scripted)";
    spdlog::info("t={:.1f} s scripted command: {}", model_->mission_time_s(), a.label);
    Act(a, now);
  }
}

bool Station::Complete(double now) {
  // A ground station (re)started late hears the reports made before it through the
  // detection writers' transient-local history. It declares nothing complete before it has
  // matched every live agent's writer and given the history a moment to arrive: otherwise a
  // restart after the last report ends the mission a report short.
  const int writers = listeners_->DetectionWriters();
  if (writers != detection_writers_) {
    detection_writers_ = writers;
    writers_changed_s_ = now;
  }
  const bool history_heard = writers >= model_->tracker().AgentsAlive() &&
                             now - writers_changed_s_ >= kHistorySettleS &&
                             now - t0_ >= kHistorySettleS;
  // An agent its state reader reported silent for a lease may only be slow (a loaded host, a
  // flood on the link): the mission does not end on it until the loss is settled.
  const bool complete = model_->tracker().MissionComplete() && history_heard &&
                        model_->roster().membership().LossesSettled(now);
  if (complete && !reported_complete_) {
    reported_complete_ = true;
    spdlog::info("mission complete at {:.1f} s", model_->mission_time_s());
    if (ui_ && !o_.no_report) {
      const std::string report = WriteReportFile(SummaryJson("mission-complete", now));
      status_.banner = "MISSION COMPLETE at " +
                       std::to_string(std::lround(model_->mission_time_s())) +
                       " s; report: " + report + "  (q quits)";
    }
  }
  return complete;
}

// The console (keys and a redraw at most 5 Hz) or the headless roster. @returns false when the
// operator quit.
bool Station::Face(double now) {
  if (!ui_) {
    if (!o_.quiet && now >= next_roster_s_) PrintRoster(now);
    return true;
  }
  bool keep = true;
  for (const auto& a : ui_->PollKeys(*model_, status_)) {
    keep = Act(a, now) && keep;
    next_draw_s_ = now;
  }
  if (!keep) return false;
  if (now >= next_draw_s_) {
    ui_->Draw(*model_, now, status_);
    next_draw_s_ = now + 0.2;
  }
  return true;
}

void Station::PrintRoster(double now) {
  const auto& tr = model_->tracker();
  std::cout << model_->roster().Render(now, now - t0_) << std::flush;
  std::printf(
      "mission t=%6.1f s  coverage %5.1f %%  survivors reported %d/%zu, rescued %d  "
      "agents alive %d/%zu  leader %u term %u  rejected %llu\n",
      std::max(0.0, clock_.Now()), 100.0 * tr.coverage(), tr.SurvivorsReported(),
      scenario_->survivors.size(), tr.SurvivorsRescued(), tr.AgentsAlive(),
      scenario_->agents.size(), tr.leader(), tr.term(),
      static_cast<unsigned long long>(model_->RejectedTotal()));
  std::fflush(stdout);
  next_roster_s_ += o_.roster_period_s;
}

// An operator's action, carried out. @returns false for a quit.
bool Station::Act(const OperatorAction& a, double now) {
  using K = OperatorAction::Kind;
  switch (a.kind) {
    case K::kQuit:
      reason_ = "operator";
      return false;
    case K::kCommand: {
      types::MissionCommand c;
      c.kind = a.command;
      c.region = a.region;
      std::vector<types::AgentId> expect = a.targets;
      if (a.command == types::CommandKind::kStart) {
        clock_ = {app::WallNowNs() + 2'000'000'000LL, scenario_->time_scale};
        c.epoch_unix_ns = clock_.epoch_unix_ns;
        c.time_scale = clock_.time_scale;
        start_sent_ = true;
        for (const auto& s : scenario_->agents) expect.push_back(s.id);
      } else if (expect.empty()) {
        expect = model_->LiveAgents();
      }
      bus_->Send(c, a.targets, a.label, expect, model_.get(), now);
      return true;
    }
    case K::kFault:
      bus_->SendFault(a.fault, a.label, model_.get(), now);
      return true;
    case K::kLoadScenario:
      LoadScenario(a.path);
      return true;
    case K::kReplaySpeed:
    case K::kReplayPause:
      return true;
  }
  return true;
}

// The console's scenario load: checked, and adopted only before the start and for the same
// agents.
void Station::LoadScenario(const std::string& path) {
  try {
    auto loaded = std::make_unique<mission::Scenario>(mission::LoadScenarioFile(path));
    const std::string what = path + ": valid: " + loaded->name + ", " +
                             std::to_string(loaded->agents.size()) + " agents, strategy " +
                             mission::ToString(loaded->strategy);
    bool same_agents = loaded->agents.size() == scenario_->agents.size();
    for (size_t k = 0; same_agents && k < loaded->agents.size(); ++k) {
      same_agents = loaded->agents[k].id == scenario_->agents[k].id &&
                    loaded->agents[k].role == scenario_->agents[k].role;
    }
    if (status_.started) {
      ui_->Notice(what + "; not adopted: the mission is running");
    } else if (!same_agents) {
      ui_->Notice(what + "; not adopted: its agents differ from the swarm's");
    } else {
      if (o_.time_scale > 0.0) loaded->time_scale = o_.time_scale;
      model_.reset();
      scenario_ = std::move(loaded);
      model_ = std::make_unique<ConsoleModel>(*scenario_, membership_, o_.command_timeout_s);
      status_.faults_allowed = FaultsAllowed();
      clock_.time_scale = scenario_->time_scale;
      ui_->Notice(what + "; adopted");
    }
    spdlog::info("{}", what);
  } catch (const mission::ScenarioError& e) {
    ui_->Notice(path + ": " + (e.problems().empty() ? "invalid" : e.problems().front()) +
                (e.problems().size() > 1
                     ? " (+" + std::to_string(e.problems().size() - 1) + " more)"
                     : ""));
  }
}

json Station::SummaryJson(const std::string& why, double end) const {
  return json{{"scenario", scenario_->name},
              {"source", scenario_->source},
              {"reason", why},
              {"until", o_.until_text},
              {"until_met", why == "until"},
              {"elapsed_s", end - t0_},
              {"expected_agents", model_->roster().expected()},
              {"discovered_agents", model_->roster().discovered()},
              {"lost_agents", model_->roster().lost()},
              {"agents", model_->roster().ToJson(end)},
              {"member_events", member_events_},
              {"readers", listeners_->Counters()},
              {"rejected_samples", model_->rejected()},
              {"mission", MissionJson(*scenario_, model_->tracker(), clock_.Now())},
              {"run_log", log_path_}};
}

std::string Station::WriteReportFile(const json& summary) const {
  const std::string report = o_.run_dir + "/report.html";
  std::string err;
  if (!WriteReport(*scenario_, model_->tracker(), log_path_, summary, report, &err)) {
    spdlog::error("report not written: {}", err);
    return std::string();
  }
  return report;
}

int Station::Finish() {
  ui_.reset();  // the terminal back to the shell before the summary
  const double end = app::MonotonicNowS();
  std::cout << model_->roster().Render(end, end - t0_, "final roster");
  const json summary = SummaryJson(reason_, end);
  std::ofstream(o_.run_dir + "/summary.json") << summary.dump(2) << "\n";
  log_ << json{{"t_s", end - t0_}, {"kind", "stop"}, {"reason", reason_}}.dump() << "\n";
  log_.flush();
  if (!o_.no_report) {
    const std::string report = WriteReportFile(summary);
    if (!report.empty()) std::cout << "report: " << report << std::endl;
  }
  // The terminal gets the headline figures; summary.json has everything.
  json brief = summary;
  brief.erase("member_events");
  brief.erase("readers");
  brief["mission"].erase("detections");
  brief["mission"].erase("rescue_tasks");
  json statuses = json::object();
  for (const auto& a : summary["agents"]) {
    statuses[std::to_string(a["id"].get<int>())] = a["status"];
  }
  brief["agents"] = statuses;
  brief["summary_file"] = o_.run_dir + "/summary.json";
  std::cout << brief.dump(1) << std::endl;
  return ExitCode();
}

// Waiting for the mission's end, the exit status is its verdict (0 only when complete).
int Station::ExitCode() const {
  const bool judged =
      o_.until && std::any_of(o_.until->begin(), o_.until->end(), [](const UntilClause& c) {
        return c.kind == UntilClause::Kind::kMissionComplete;
      });
  if (reason_ == "timeout") return app::kExitCondition;
  if (!judged || reason_ != "until") return app::kExitOk;
  return ledger::ExitCode(ledger::Judge(*scenario_, model_->tracker(),
                                        {model_->tracker().MissionComplete(), clock_.Now(), true})
                              .outcome);
}

}  // namespace swarm::gs
