// swarm_agent: one process per drone. It flies its simulated airframe in the scenario's world
// on mission time, driven by its brain (coordination, planning, guidance, control), and talks
// to the swarm and the ground station over DDS: state (its heartbeat), election, allocation,
// coverage, detections and rescue tasks. Everything it decides is in swarm::brain; this file
// is the edge: DDS in and out, the clock, signals and logs.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <variant>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "swarm/app/inbox.hpp"
#include "swarm/app/json.hpp"
#include "swarm/app/process.hpp"
#include "swarm/comms/id_quota.hpp"
#include "swarm/comms/pubsub.hpp"
#include "swarm/comms/rejections.hpp"
#include "swarm/coordination/claim_screen.hpp"
#include "swarm/coordination/duplicate_id.hpp"
#include "swarm/coordination/scenario_agreement.hpp"
#include "swarm/sim/runner.hpp"

namespace {

using swarm::types::AgentId;
namespace app = swarm::app;
namespace brain = swarm::brain;
namespace sim = swarm::sim;
namespace comms = swarm::comms;
namespace topics = swarm::comms::topics;
namespace types = swarm::types;

struct WriterLost {
  comms::WriterKey writer{};
};
struct StateIn {
  types::AgentState state;
  comms::WriterKey writer{};
};
struct ElectionIn {
  types::ElectionMessage message;
  comms::WriterKey writer{};
};
struct DetectionIn {
  types::Detection detection;
  comms::WriterKey writer{};
};
struct Rejected {
  std::string topic;
  std::string why;
};
using Heard = std::variant<StateIn,
                           WriterLost,
                           Rejected,
                           ElectionIn,
                           types::Allocation,
                           types::CoverageState,
                           DetectionIn,
                           types::DetectionAck,
                           types::RescueTask,
                           types::FaultCommand,
                           types::MissionCommand>;

// How long after start-up an agent that finds itself the duplicate of an id, or the odd one
// out of a scenario disagreement, still leaves though it flies (wall s): discovery on a busy
// host takes a few seconds.
constexpr double kJoinWindowS = 10.0;
// The loop's period, wall seconds: every iteration hears, flies up to now, and speaks.
constexpr double kLoopPeriodS = 0.01;
// How late the kernel may wake this process' threads: the loop steps physics to the clock, so
// a late wake costs nothing, and timers of many agents on one host expire together. At 50
// agents on the 2-core bench machine, 2.4 % to 2.0 % of a core per agent.
constexpr double kTimerSlackS = 0.002;
// Rejected samples are reported on swarm/event at most this often per topic (wall s).
constexpr double kRejectionReportS = 5.0;
// Events the edge raises (faults taken, samples rejected) are numbered apart from the brain's.
constexpr std::uint32_t kEdgeEventSeq0 = 0x80000000u;

struct Options {
  int id = 0;
  std::string scenario;
  std::int64_t epoch_unix_ns = 0;
  double time_scale = 0.0;
  app::DdsOptions dds;
  std::string log_level = "info";
  bool accept_faults = false;
  bool wait_start = false;
  double clock_offset_ms = 0.0;
};

// Rejected samples are logged here and queued for the loop, which reports them as events.
template <typename Topic>
typename comms::Reader<Topic>::OnRejected QueueRejections(app::Inbox<Heard>* inbox) {
  return [inbox](const std::string& why, const comms::SampleMeta& m) {
    spdlog::warn("rejected a {} sample from writer {}: {}", Topic::kName, comms::ToString(m.writer),
                 why);
    inbox->Push(Rejected{Topic::kName, why});
  };
}

// A reader that queues every valid sample with its writer (as In{sample, writer}), and every
// rejected one: for what is judged per writer (claims, new-id quotas).
template <typename Topic, typename In>
std::unique_ptr<comms::Reader<Topic>> ListenWithWriter(comms::Node* node,
                                                       app::Inbox<Heard>* inbox,
                                                       std::string* error,
                                                       AgentId addressed_to = types::kNoAgent) {
  typename comms::Reader<Topic>::Callbacks cb;
  cb.on_sample = [inbox](const typename Topic::Core& s, const comms::SampleMeta& m) {
    inbox->Push(In{s, m.writer});
  };
  cb.on_rejected = QueueRejections<Topic>(inbox);
  return comms::Reader<Topic>::Create(node, cb, error, addressed_to);
}

// A reader that queues every valid sample for the loop, and every rejected one.
template <typename Topic>
std::unique_ptr<comms::Reader<Topic>> Listen(comms::Node* node,
                                             app::Inbox<Heard>* inbox,
                                             std::string* error,
                                             AgentId addressed_to = types::kNoAgent) {
  typename comms::Reader<Topic>::Callbacks cb;
  cb.on_sample = [inbox](const typename Topic::Core& s, const comms::SampleMeta&) {
    inbox->Push(s);
  };
  cb.on_rejected = QueueRejections<Topic>(inbox);
  return comms::Reader<Topic>::Create(node, cb, error, addressed_to);
}

int Run(const Options& o) {
  swarm::mission::Scenario scenario;
  if (!app::LoadScenarioOrReport(o.scenario, &scenario)) return app::kExitUsage;
  if (o.time_scale > 0.0) scenario.time_scale = o.time_scale;
  const auto* spec = scenario.FindAgent(static_cast<AgentId>(o.id));
  if (spec == nullptr) {
    spdlog::error("{}: agents: no agent with id {} (--id)", o.scenario, o.id);
    return app::kExitUsage;
  }
  comms::NodeConfig config;
  std::string error;
  if (!app::MakeNodeConfig(o.dds, scenario, "agent_" + std::to_string(o.id), o.id, &config,
                           &error)) {
    spdlog::error("{}", error);
    return app::kExitUsage;
  }
  auto node = comms::Node::Create(config, &error);
  if (!node) {
    spdlog::error("{}", error);
    return app::kExitFailure;
  }
  app::Inbox<Heard> inbox;
  auto state_w = comms::Writer<topics::State>::Create(node.get(), &error);
  auto election_w = state_w ? comms::Writer<topics::Election>::Create(node.get(), &error) : nullptr;
  auto allocation_w =
      election_w ? comms::Writer<topics::AllocationTopic>::Create(node.get(), &error) : nullptr;
  auto coverage_w =
      allocation_w ? comms::Writer<topics::Coverage>::Create(node.get(), &error) : nullptr;
  auto detection_w =
      coverage_w ? comms::Writer<topics::DetectionTopic>::Create(node.get(), &error) : nullptr;
  auto rescue_w = detection_w ? comms::Writer<topics::Rescue>::Create(node.get(), &error) : nullptr;
  auto event_w = rescue_w ? comms::Writer<topics::EventTopic>::Create(node.get(), &error) : nullptr;
  auto ack_w =
      event_w ? comms::Writer<topics::CommandAckTopic>::Create(node.get(), &error) : nullptr;
  if (!ack_w) {
    spdlog::error("{}", error);
    return app::kExitFailure;
  }
  comms::Reader<topics::State>::Callbacks state_cb;
  state_cb.on_sample = [&](const types::AgentState& s, const comms::SampleMeta& m) {
    inbox.Push(StateIn{s, m.writer});
  };
  state_cb.on_writer_lost = [&](const comms::WriterKey& w) { inbox.Push(WriterLost{w}); };
  state_cb.on_rejected = QueueRejections<topics::State>(&inbox);
  auto state_r = comms::Reader<topics::State>::Create(node.get(), state_cb, &error);
  // Votes and pre-vote replies reach the candidate they answer, not every agent.
  auto election_r =
      state_r ? ListenWithWriter<topics::Election, ElectionIn>(node.get(), &inbox, &error, spec->id)
              : nullptr;
  auto allocation_r =
      election_r ? Listen<topics::AllocationTopic>(node.get(), &inbox, &error) : nullptr;
  auto coverage_r = allocation_r ? Listen<topics::Coverage>(node.get(), &inbox, &error) : nullptr;
  auto detection_r =
      coverage_r ? ListenWithWriter<topics::DetectionTopic, DetectionIn>(node.get(), &inbox, &error)
                 : nullptr;
  auto ack_r =
      detection_r ? Listen<topics::DetectionAckTopic>(node.get(), &inbox, &error) : nullptr;
  auto rescue_r = ack_r ? Listen<topics::Rescue>(node.get(), &inbox, &error) : nullptr;
  auto command_r = rescue_r ? Listen<topics::Command>(node.get(), &inbox, &error) : nullptr;
  if (!command_r) {
    spdlog::error("{}", error);
    return app::kExitFailure;
  }
  // Under DDS-Security, reading swarm/fault is a grant of its own (swarm_pki --allow-faults):
  // without it the agent flies on, taking no faults.
  const bool wants_faults = o.accept_faults || scenario.fault_injection;
  std::unique_ptr<comms::Reader<topics::Fault>> fault_r;
  if (wants_faults || config.security_dir.empty()) {
    fault_r = Listen<topics::Fault>(node.get(), &inbox, &error);
  }
  if (!fault_r) {
    if (config.security_dir.empty()) {
      spdlog::error("{}", error);
      return app::kExitFailure;
    }
    spdlog::info("no permission to read swarm/fault: this agent takes no faults");
  }

  // The mission clock: from the command line, or (--wait-start) from the start command.
  std::optional<app::MissionClock> clock;
  if (!o.wait_start) {
    clock = app::MissionClock{o.epoch_unix_ns != 0 ? o.epoch_unix_ns : app::WallNowNs(),
                              scenario.time_scale};
  }
  sim::RunnerParams params;
  params.state_period_s = config.timing.state_period_s;
  params.brain.membership.suspect_after_s = config.timing.state_lease_s();
  params.brain.membership.lost_after_s = app::MemberLostAfterS(config);
  const std::uint32_t incarnation = std::random_device{}();
  std::unique_ptr<sim::AgentRunner> runner;
  try {
    runner = std::make_unique<sim::AgentRunner>(scenario, spec->id, incarnation, params,
                                                scenario.seed * 1000003ULL + spec->id);
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}: agents: agent {}: {}", o.scenario, o.id, e.what());
    return app::kExitUsage;
  }
  spdlog::info(
      "agent {} ({}, airframe {}) up: start ({:.1f}, {:.1f}, {:.1f}) m, domain {}, transport {}, "
      "{} discovery, state every {:.0f} ms, time scale {}, strategy {}",
      spec->id, types::ToString(spec->role), spec->airframe, spec->start_W.x(), spec->start_W.y(),
      spec->start_W.z(), config.domain_id, comms::ToString(config.transport),
      config.static_discovery             ? "static"
      : !config.discovery_servers.empty() ? "server"
                                          : "simple",
      config.timing.state_period_s * 1e3, scenario.time_scale,
      swarm::mission::ToString(scenario.strategy));
  const auto searchers = static_cast<std::size_t>(
      std::count_if(scenario.agents.begin(), scenario.agents.end(),
                    [](const auto& a) { return a.role == types::Role::kSearch; }));
  if (scenario.strategy == swarm::mission::Strategy::kHybrid &&
      scenario.meeting_points_W.size() < searchers) {
    spdlog::warn(
        "strategy hybrid needs a meeting point per searcher ({} for {}): flying "
        "distributed search",
        scenario.meeting_points_W.size(), searchers);
  }
  // Physics may catch up at most this much mission time per iteration; beyond, it lags.
  const int max_steps = static_cast<int>(20.0 * kLoopPeriodS * scenario.time_scale / 1e-3) + 1;
  std::map<comms::WriterKey, AgentId> writer_agent;
  const double started_s = app::MonotonicNowS();
  double next_s = started_s, lag_reported_s = -1e9, duplicate_reported_s = -1e9;
  // Only an agent that is joining may leave for a duplicate id or a scenario disagreement: on
  // the ground, climbing off it, or within its first kJoinWindowS (a newcomer started with the
  // swarm's epoch takes off before discovery can tell it of the others). One flying on never
  // does: a forged state must not take a drone out of the swarm; it alarms instead.
  auto may_leave = [&]() {
    const types::Mode m = runner->brain().mode();
    return m == types::Mode::kIdle || m == types::Mode::kTakeoff ||
           app::MonotonicNowS() - started_s < kJoinWindowS;
  };
  // Another process claims our id (Fast DDS then moves one of us to another id's ports, so
  // nothing else would notice): true when this process is the one that must leave.
  auto is_duplicate = [&](const types::AgentState& other, double now_s) {
    const auto verdict = swarm::coordination::JudgeDuplicate({runner->state_seq(), incarnation},
                                                             {other.seq, other.incarnation});
    if (verdict == swarm::coordination::DuplicateVerdict::kLeave && may_leave()) {
      spdlog::error(
          "agent id {} is already in use by another process (incarnation {}, {} states said "
          "against our {}); this process leaves",
          spec->id, other.incarnation, other.seq, runner->state_seq());
      return true;
    }
    if (now_s - duplicate_reported_s > 5.0) {
      spdlog::error("another process also claims agent id {} (incarnation {}); {}", spec->id,
                    other.incarnation,
                    verdict == swarm::coordination::DuplicateVerdict::kLeave
                        ? "it was here first, but this agent flies on (stop one of the two)"
                        : "it must leave");
      duplicate_reported_s = now_s;
    }
    return false;
  };
  types::Mode last_mode = types::Mode::kIdle;
  std::uint32_t edge_events = kEdgeEventSeq0;
  brain::Brain& b = runner->brain();
  // What no single sample shows: terms going back or jumping out of reach.
  swarm::coordination::ClaimScreen screen;
  comms::RejectionDigest rejections(kRejectionReportS);
  comms::NewIdQuota detection_quota;  // how fast one writer may report new survivors
  // A sample that speaks for an agent the scenario does not list is rejected and counted (the
  // brain would drop it without a word).
  auto listed = [&](AgentId id, const char* topic) {
    if (scenario.FindAgent(id) != nullptr) return true;
    const std::string why = "agent " + std::to_string(id) + " is not in the scenario";
    spdlog::warn("rejected a {} sample: {}", topic, why);
    rejections.Note(topic, why);
    return false;
  };
  // Peers that fly another scenario file: the odd one out leaves, the others reject it.
  swarm::coordination::ScenarioAgreement agreement(scenario.digest);
  std::optional<int> leave_code;  // set when this process must leave
  auto same_scenario = [&](const types::AgentState& peer) {
    using V = swarm::coordination::ScenarioAgreement::Verdict;
    const V v = agreement.Heard(peer.agent_id, peer.scenario_digest, peer.seq, runner->state_seq());
    if (v == V::kSame) return true;
    if (v == V::kLeave && may_leave()) {
      spdlog::error(
          "{}: this agent flies scenario {:016x}, but agent {} (and as many peers or more) fly "
          "{:016x}: another file, or another version of it; this process leaves",
          o.scenario, scenario.digest, peer.agent_id, peer.scenario_digest);
      leave_code = app::kExitUsage;
      return false;
    }
    const std::string why =
        "agent " + std::to_string(peer.agent_id) + " flies another scenario (digest " +
        app::DigestHex(peer.scenario_digest) + ", ours " + app::DigestHex(scenario.digest) + ")";
    spdlog::warn("rejected a {} sample: {}", topics::State::kName, why);
    rejections.Note(topics::State::kName, why);
    return false;
  };
  // A sample the screen does not believe is rejected like one the validator refused.
  auto screened = [&](const auto& sample, const char* topic, const auto&... writer) {
    screen.SetOwnTerm(b.election().term());
    const std::optional<std::string> why = screen.Check(sample, writer...);
    if (!why) return true;
    spdlog::warn("rejected a {} sample: {}", topic, *why);
    rejections.Note(topic, *why);
    return false;
  };
  bool muted = false;
  brain::Outbox out;
  auto publish = [&]() {
    if (muted) {  // a comms fault: the radio says nothing
      out.Clear();
      return;
    }
    for (const auto& m : out.election) election_w->Write(m);
    for (const auto& m : out.allocation) allocation_w->Write(m);
    for (const auto& m : out.coverage) coverage_w->Write(m);
    for (const auto& m : out.detection) detection_w->Write(m);
    for (const auto& m : out.rescue) rescue_w->Write(m);
    for (const auto& e : out.event) {
      event_w->Write(e);
      const auto level = e.severity == types::Severity::kAlarm     ? spdlog::level::err
                         : e.severity == types::Severity::kWarning ? spdlog::level::warn
                                                                   : spdlog::level::info;
      spdlog::log(level, "t={:.1f} s {}: {}", e.mission_time_s, e.code, e.text);
    }
    out.Clear();
  };
  std::map<std::uint64_t, types::CommandAck> answered;  // by command id: a repeat is re-acked
  std::map<std::uint64_t, types::CommandAck> faults_answered;  // by fault id, likewise
  auto answer = [&](const types::MissionCommand& c, bool accepted, const std::string& reason,
                    double t) {
    types::CommandAck ack{spec->id, c.command_id, accepted, reason.substr(0, 128), t};
    answered[c.command_id] = ack;
    if (!muted) ack_w->Write(ack);
    spdlog::log(accepted ? spdlog::level::info : spdlog::level::warn,
                "t={:.1f} s command {} ({}) {}{}{}", t, c.command_id, types::ToString(c.kind),
                accepted ? "accepted" : "refused", reason.empty() ? "" : ": ", reason);
  };
  auto on_command = [&](const types::MissionCommand& c) {
    if (c.target_id != spec->id && c.target_id != types::kNoAgent) return;
    const double t = clock ? clock->Now() : 0.0;
    if (const auto it = answered.find(c.command_id); it != answered.end()) {
      if (!muted) ack_w->Write(it->second);  // the ground station repeats until it hears us
      return;
    }
    if (c.kind == types::CommandKind::kStart) {
      if (c.epoch_unix_ns <= 0 || !(c.time_scale >= 0.01 && c.time_scale <= 1000.0)) {
        answer(c, false, "start needs an epoch and a time scale in [0.01, 1000]", t);
      } else if (!clock) {
        if (c.time_scale != scenario.time_scale) {
          scenario.time_scale = c.time_scale;
          runner->SetTimeScale(c.time_scale);
        }
        clock = app::MissionClock{c.epoch_unix_ns, c.time_scale};
        answer(c, true, "", clock->Now());
        spdlog::info("mission started by command {}: time scale {}, mission time now {:.1f} s",
                     c.command_id, c.time_scale, clock->Now());
      } else if (clock->epoch_unix_ns == c.epoch_unix_ns && clock->time_scale == c.time_scale) {
        answer(c, true, "already started", t);
      } else {
        answer(c, false, "already started with another epoch or time scale", t);
      }
      return;
    }
    if (!clock) {
      answer(c, false, "the mission has not started", t);
      return;
    }
    const brain::CommandReply r = runner->OnCommand(c, t, &out);
    answer(c, r.accepted, r.reason, t);
  };
  // Rejections since the last report, on swarm/event: the operator learns someone sends
  // what the swarm does not believe, without one event per sample.
  auto report_rejections = [&](double now_s, double t) {
    for (const comms::RejectionSummary& r : rejections.Due(now_s)) {
      types::Event ev;
      ev.source_id = spec->id;
      ev.seq = ++edge_events;
      ev.mission_time_s = t;
      ev.severity = types::Severity::kWarning;
      ev.code = "sample_rejected";
      ev.text = r.Text();
      if (!muted) event_w->Write(ev);
    }
  };
  // Discovery, reported once: when this agent's state reader has matched every peer's writer.
  const int peers = static_cast<int>(scenario.agents.size()) - 1;
  bool all_matched = peers <= 0;
  double next_match_check_s = started_s;
  auto check_matched = [&](double now_s) {
    if (all_matched || now_s < next_match_check_s) return;
    next_match_check_s = now_s + 0.1;
    if (state_r->matched_writers() - 1 >= peers) {  // our own writer is matched too
      all_matched = true;
      spdlog::info("discovery: all {} peers' state writers matched {:.2f} s after start", peers,
                   now_s - started_s);
    }
  };
  double next_waiting_state_s = started_s;
  while (!app::StopRequested()) {
    const double now_s = app::MonotonicNowS();
    check_matched(now_s);
    for (const std::string& who : node->TakeAuthenticationFailures()) {
      const std::string why = "participant " + who +
                              " failed to authenticate (another CA, or "
                              "an identity revoked or expired)";
      spdlog::warn("{}", why);
      rejections.Note("authentication", why);
    }
    state_r->PollSilence();  // peers silent for the lease: WriterLost in the inbox
    if (!clock) {
      // Waiting for the start command: heartbeats, commands, and nothing else moves.
      for (Heard& h : inbox.Drain()) {
        if (auto* c = std::get_if<types::MissionCommand>(&h)) on_command(*c);
        if (auto* rj = std::get_if<Rejected>(&h)) rejections.Note(rj->topic, rj->why);
        // The screen learns every agent's term before the start, and judges what it hears.
        if (auto* s = std::get_if<StateIn>(&h); s && s->state.agent_id != spec->id) {
          if (listed(s->state.agent_id, topics::State::kName) && same_scenario(s->state)) {
            screened(s->state, topics::State::kName, s->writer);
          }
          if (leave_code) return *leave_code;
        } else if (s && s->state.incarnation != incarnation && is_duplicate(s->state, now_s)) {
          return app::kExitUsage;
        }
        if (auto* e = std::get_if<ElectionIn>(&h); e && e->message.sender_id != spec->id) {
          screened(e->message, topics::Election::kName, e->writer);
        }
      }
      report_rejections(now_s, 0.0);
      if (!clock) {
        if (now_s >= next_waiting_state_s) {
          state_w->Write(runner->WaitingState());
          next_waiting_state_s = now_s + config.timing.state_period_s;
        }
        app::SleepUntil(now_s + kLoopPeriodS);
        continue;
      }
      next_s = app::MonotonicNowS();
    }
    const double t = clock->Now();
    const bool was_muted = muted;
    muted = runner->CommsMuted(t);
    if (muted != was_muted) {
      spdlog::warn("t={:.1f} s comms fault: radio {}", t, muted ? "silent" : "back");
    }
    for (Heard& h : inbox.Drain()) {
      if (muted && !std::holds_alternative<types::FaultCommand>(h)) continue;  // hears nothing
      if (auto* rj = std::get_if<Rejected>(&h)) {
        rejections.Note(rj->topic, rj->why);
      } else if (auto* s = std::get_if<StateIn>(&h)) {
        if (s->state.agent_id == spec->id) {
          if (s->state.incarnation == incarnation) continue;  // our own sample
          if (is_duplicate(s->state, now_s)) return app::kExitUsage;
          continue;
        }
        if (!listed(s->state.agent_id, topics::State::kName)) continue;
        if (!same_scenario(s->state)) {
          if (leave_code) return *leave_code;
          continue;
        }
        if (!screened(s->state, topics::State::kName, s->writer)) continue;
        writer_agent[s->writer] = s->state.agent_id;
        b.OnState(s->state, t, &out);
      } else if (auto* l = std::get_if<WriterLost>(&h)) {
        const auto it = writer_agent.find(l->writer);
        if (it != writer_agent.end()) b.OnPeerLost(it->second, t, &out);
      } else if (auto* e = std::get_if<ElectionIn>(&h)) {
        if (e->message.sender_id != spec->id &&
            listed(e->message.sender_id, topics::Election::kName) &&
            screened(e->message, topics::Election::kName, e->writer)) {
          b.OnElection(e->message, t, &out);
        }
      } else if (auto* a = std::get_if<types::Allocation>(&h)) {
        if (listed(a->issuer_id, topics::AllocationTopic::kName) &&
            screened(*a, topics::AllocationTopic::kName)) {
          b.OnAllocation(*a, t, &out);
        }
      } else if (auto* c = std::get_if<types::CoverageState>(&h)) {
        if (c->agent_id != spec->id && listed(c->agent_id, topics::Coverage::kName)) {
          b.OnCoverage(*c, t);
        }
      } else if (auto* d = std::get_if<DetectionIn>(&h)) {
        if (!listed(d->detection.reporter_id, topics::DetectionTopic::kName)) continue;
        if (detection_quota.Admit(d->writer, d->detection.detection_id, now_s)) {
          b.OnDetection(d->detection, t);
        } else {
          rejections.Note(topics::DetectionTopic::kName, detection_quota.Refusal());
        }
      } else if (auto* k = std::get_if<types::DetectionAck>(&h)) {
        b.OnDetectionAck(*k, t);
      } else if (auto* r = std::get_if<types::RescueTask>(&h)) {
        b.OnRescue(*r, t, &out);
      } else if (auto* mc = std::get_if<types::MissionCommand>(&h)) {
        on_command(*mc);
      } else if (auto* f = std::get_if<types::FaultCommand>(&h)) {
        if (f->target_id != spec->id && f->target_id != types::kNoAgent) continue;
        // Injectors send a fault again until it is answered: taken once, answered again.
        if (const auto it = faults_answered.find(f->fault_id); it != faults_answered.end()) {
          if (!muted) ack_w->Write(it->second);
          continue;
        }
        types::Event ev;
        ev.source_id = spec->id;
        ev.seq = ++edge_events;
        ev.mission_time_s = t;
        const std::string what =
            std::string(types::ToString(f->kind)) + " fault " + std::to_string(f->fault_id);
        std::string refusal;
        if (!o.accept_faults && !scenario.fault_injection) {
          refusal = "this mission takes no faults (no --accept-faults, no fault_injection)";
        } else if (!runner->AddFault(*f)) {
          refusal = "no motor " + std::to_string(f->index);
        }
        ev.severity = types::Severity::kWarning;
        ev.code = refusal.empty() ? "fault_accepted" : "fault_refused";
        ev.text = refusal.empty() ? what + " accepted (magnitude " + std::to_string(f->magnitude) +
                                        ", from " + std::to_string(f->start_mission_s) + " s)"
                                  : what + " refused: " + refusal;
        out.event.push_back(ev);
        // Acknowledged like a command, under its fault id, for the console that sent it.
        const types::CommandAck fault_ack{spec->id, f->fault_id, refusal.empty(),
                                          refusal.substr(0, 128), t};
        faults_answered[f->fault_id] = fault_ack;
        if (!muted) ack_w->Write(fault_ack);
      }
    }
    runner->AdvanceTo(t, &out, max_steps);
    publish();
    report_rejections(now_s, t);
    const double lag_s = t - runner->time_s();
    if (lag_s > 1.0 && now_s - lag_reported_s > 10.0) {
      spdlog::warn("physics is {:.1f} mission s behind: the machine cannot keep time scale {}",
                   lag_s, scenario.time_scale);
      lag_reported_s = now_s;
    }
    if (runner->StateDue(t)) {
      const types::AgentState s = runner->MakeState(t);
      if (!muted && !state_w->Write(s)) spdlog::warn("state sample {} not written", s.seq);
      if (s.mode != last_mode) {
        spdlog::info("t={:.1f} s mode {} at ({:.0f}, {:.0f}, {:.0f}) m, battery {:.0f} %", t,
                     types::ToString(s.mode), s.p_W.x(), s.p_W.y(), s.p_W.z(),
                     100.0 * s.battery_soc);
        last_mode = s.mode;
      }
    }
    next_s += kLoopPeriodS;
    if (next_s < now_s) next_s = now_s;  // we fell behind: skip, do not burst
    app::SleepUntil(next_s);
  }
  app::ExitIfTeardownHangs(5.0, app::kExitOk);
  spdlog::info("agent {} stopping on signal {} at mission time {:.1f} s, mode {}", spec->id,
               app::StopSignal(), clock ? clock->Now() : 0.0, types::ToString(b.mode()));
  return app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  app::InstallStopSignals();
  app::SetTimerSlack(kTimerSlackS);  // before any thread: every DDS thread inherits it
  CLI::App cli{"swarmsar agent: one process per drone"};
  Options o;
  cli.add_option("--id", o.id, "agent id, as listed in the scenario")
      ->required()
      ->check(CLI::Range(1, comms::kMaxAgentId));
  cli.add_option("--scenario", o.scenario, "scenario file (YAML)")->required();
  auto* epoch = cli.add_option("--epoch-unix-ns", o.epoch_unix_ns,
                               "wall-clock instant of mission time 0 (default: now)");
  cli.add_option("--time-scale", o.time_scale,
                 "mission seconds per wall second (default: the scenario's); every process of "
                 "a mission must use the same")
      ->check(CLI::Range(0.01, 1000.0));
  cli.add_flag("--wait-start", o.wait_start,
               "wait on the ground for the operator's start command (swarm/command), which "
               "sets the mission epoch and time scale")
      ->excludes(epoch);
  cli.add_flag("--accept-faults", o.accept_faults,
               "honour fault injection on swarm/fault (for test campaigns; off by default)");
  cli.add_option("--clock-offset-ms", o.clock_offset_ms,
                 "run this process' wall clock that far ahead of the host's (tests of hosts "
                 "whose clocks disagree)")
      ->check(CLI::Range(-60000.0, 60000.0));
  cli.add_option("--log-level", o.log_level, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  app::AddDdsOptions(&cli, &o.dds);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : app::kExitUsage;
  }
  spdlog::set_pattern("%H:%M:%S.%e [agent " + std::to_string(o.id) + "] %^%l%$ %v");
  spdlog::set_level(spdlog::level::from_str(o.log_level));
  if (o.clock_offset_ms != 0.0) {
    app::SetWallClockOffsetNs(static_cast<std::int64_t>(o.clock_offset_ms * 1e6));
    spdlog::warn("this agent's clock runs {} ms ahead of the host's (--clock-offset-ms)",
                 o.clock_offset_ms);
  }
  return Run(o);
}
