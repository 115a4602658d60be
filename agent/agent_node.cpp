// One drone's process edge: see agent_node.hpp.
#include "agent_node.hpp"

#include <algorithm>
#include <random>

#include <spdlog/spdlog.h>

#include "swarm/app/json.hpp"
#include "swarm/coordination/duplicate_id.hpp"

namespace swarm::agent {
namespace {

using types::AgentId;
namespace topics = comms::topics;

// How long after start-up an agent that finds itself the duplicate of an id, or the odd one
// out of a scenario disagreement, still leaves though it flies (wall s): discovery on a busy
// host takes a few seconds.
constexpr double kJoinWindowS = 10.0;
// The loop's period, wall seconds: every iteration hears, flies up to now, and speaks.
constexpr double kLoopPeriodS = 0.01;
// Rejected samples are reported on swarm/event at most this often per topic (wall s).
constexpr double kRejectionReportS = 5.0;
// Events the edge raises (faults taken, samples rejected) are numbered apart from the brain's.
constexpr std::uint32_t kEdgeEventSeq0 = 0x80000000u;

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
                                             std::string* error) {
  typename comms::Reader<Topic>::Callbacks cb;
  cb.on_sample = [inbox](const typename Topic::Core& s, const comms::SampleMeta&) {
    inbox->Push(s);
  };
  cb.on_rejected = QueueRejections<Topic>(inbox);
  return comms::Reader<Topic>::Create(node, cb, error);
}

}  // namespace

AgentNode::AgentNode(const AgentOptions& options)
    : o_(options), edge_events_(kEdgeEventSeq0), rejections_(kRejectionReportS), agreement_(0) {}

std::unique_ptr<AgentNode> AgentNode::Init(const AgentOptions& options, int* exit_code) {
  std::unique_ptr<AgentNode> n(new AgentNode(options));
  if (!n->Open(exit_code)) return nullptr;
  return n;
}

bool AgentNode::Open(int* exit_code) {
  *exit_code = app::kExitUsage;
  if (!app::LoadScenarioOrReport(o_.scenario, &scenario_)) return false;
  if (o_.time_scale > 0.0) scenario_.time_scale = o_.time_scale;
  spec_ = scenario_.FindAgent(static_cast<AgentId>(o_.id));
  if (spec_ == nullptr) {
    spdlog::error("{}: agents: no agent with id {} (--id)", o_.scenario, o_.id);
    return false;
  }
  std::string error;
  if (!app::MakeNodeConfig(o_.dds, scenario_, "agent_" + std::to_string(o_.id), o_.id, &config_,
                           &error)) {
    spdlog::error("{}", error);
    return false;
  }
  *exit_code = app::kExitFailure;
  node_ = comms::Node::Create(config_, &error);
  if (!node_ || !OpenWriters(&error) || !OpenReaders(&error)) {
    spdlog::error("{}", error);
    return false;
  }
  if (!o_.wait_start) {
    clock_ = app::MissionClock{o_.epoch_unix_ns != 0 ? o_.epoch_unix_ns : app::WallNowNs(),
                               scenario_.time_scale};
  }
  sim::RunnerParams params;
  params.state_period_s = config_.timing.state_period_s;
  params.brain.membership.suspect_after_s = config_.timing.state_lease_s();
  params.brain.membership.lost_after_s = app::MemberLostAfterS(config_);
  incarnation_ = std::random_device{}();
  try {
    runner_ = std::make_unique<sim::AgentRunner>(scenario_, spec_->id, incarnation_, params,
                                                 scenario_.seed * 1000003ULL + spec_->id);
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}: agents: agent {}: {}", o_.scenario, o_.id, e.what());
    *exit_code = app::kExitUsage;
    return false;
  }
  SayUp();
  // Physics may catch up at most this much mission time per iteration; beyond, it lags.
  max_steps_ = static_cast<int>(20.0 * kLoopPeriodS * scenario_.time_scale / 1e-3) + 1;
  agreement_ = coordination::ScenarioAgreement(scenario_.digest);
  started_s_ = next_s_ = next_match_check_s_ = next_waiting_state_s_ = app::MonotonicNowS();
  peers_ = static_cast<int>(scenario_.agents.size()) - 1;
  all_matched_ = peers_ <= 0;
  return true;
}

bool AgentNode::OpenWriters(std::string* error) {
  comms::Node* n = node_.get();
  state_w_ = comms::Writer<topics::State>::Create(n, error);
  if (state_w_) election_w_ = comms::Writer<topics::Election>::Create(n, error);
  if (election_w_) allocation_w_ = comms::Writer<topics::AllocationTopic>::Create(n, error);
  if (allocation_w_) coverage_w_ = comms::Writer<topics::Coverage>::Create(n, error);
  if (coverage_w_) detection_w_ = comms::Writer<topics::DetectionTopic>::Create(n, error);
  if (detection_w_) rescue_w_ = comms::Writer<topics::Rescue>::Create(n, error);
  if (rescue_w_) event_w_ = comms::Writer<topics::EventTopic>::Create(n, error);
  if (event_w_) ack_w_ = comms::Writer<topics::CommandAckTopic>::Create(n, error);
  return ack_w_ != nullptr;
}

bool AgentNode::OpenReaders(std::string* error) {
  comms::Node* n = node_.get();
  comms::Reader<topics::State>::Callbacks state_cb;
  state_cb.on_sample = [this](const types::AgentState& s, const comms::SampleMeta& m) {
    inbox_.Push(StateIn{s, m.writer});
  };
  state_cb.on_writer_lost = [this](const comms::WriterKey& w) { inbox_.Push(WriterLost{w}); };
  state_cb.on_rejected = QueueRejections<topics::State>(&inbox_);
  state_r_ = comms::Reader<topics::State>::Create(n, state_cb, error);
  // Votes and pre-vote replies reach the candidate they answer, not every agent.
  if (state_r_) {
    election_r_ = ListenWithWriter<topics::Election, ElectionIn>(n, &inbox_, error, spec_->id);
  }
  if (election_r_) allocation_r_ = Listen<topics::AllocationTopic>(n, &inbox_, error);
  if (allocation_r_) coverage_r_ = Listen<topics::Coverage>(n, &inbox_, error);
  if (coverage_r_) {
    detection_r_ = ListenWithWriter<topics::DetectionTopic, DetectionIn>(n, &inbox_, error);
  }
  if (detection_r_) ack_r_ = Listen<topics::DetectionAckTopic>(n, &inbox_, error);
  if (ack_r_) rescue_r_ = Listen<topics::Rescue>(n, &inbox_, error);
  if (rescue_r_) command_r_ = Listen<topics::Command>(n, &inbox_, error);
  if (!command_r_) return false;
  // Under DDS-Security, reading swarm/fault is a grant of its own (swarm_pki --allow-faults):
  // without it the agent flies on, taking no faults.
  const bool wants_faults = o_.accept_faults || scenario_.fault_injection;
  if (wants_faults || config_.security_dir.empty()) {
    fault_r_ = Listen<topics::Fault>(n, &inbox_, error);
  }
  if (!fault_r_) {
    if (config_.security_dir.empty()) return false;
    spdlog::info("no permission to read swarm/fault: this agent takes no faults");
  }
  return true;
}

void AgentNode::SayUp() const {
  spdlog::info(
      "agent {} ({}, airframe {}) up: start ({:.1f}, {:.1f}, {:.1f}) m, domain {}, transport {}, "
      "{} discovery, state every {:.0f} ms, time scale {}, strategy {}",
      spec_->id, types::ToString(spec_->role), spec_->airframe, spec_->start_W.x(),
      spec_->start_W.y(), spec_->start_W.z(), config_.domain_id, comms::ToString(config_.transport),
      config_.static_discovery             ? "static"
      : !config_.discovery_servers.empty() ? "server"
                                           : "simple",
      config_.timing.state_period_s * 1e3, scenario_.time_scale,
      mission::ToString(scenario_.strategy));
  const auto searchers = static_cast<std::size_t>(
      std::count_if(scenario_.agents.begin(), scenario_.agents.end(),
                    [](const auto& a) { return a.role == types::Role::kSearch; }));
  if (scenario_.strategy == mission::Strategy::kHybrid &&
      scenario_.meeting_points_W.size() < searchers) {
    spdlog::warn(
        "strategy hybrid needs a meeting point per searcher ({} for {}): flying "
        "distributed search",
        scenario_.meeting_points_W.size(), searchers);
  }
}

// --- Judging what is heard -------------------------------------------------------------------

// Only an agent that is joining may leave for a duplicate id or a scenario disagreement: on
// the ground, climbing off it, or within its first kJoinWindowS (a newcomer started with the
// swarm's epoch takes off before discovery can tell it of the others). One flying on never
// does: a forged state must not take a drone out of the swarm; it alarms instead.
bool AgentNode::MayLeave() const {
  const types::Mode m = runner_->brain().mode();
  return m == types::Mode::kIdle || m == types::Mode::kTakeoff ||
         app::MonotonicNowS() - started_s_ < kJoinWindowS;
}

// Another process claims our id (Fast DDS then moves one of us to another id's ports, so
// nothing else would notice): true when this process is the one that must leave.
bool AgentNode::IsDuplicate(const types::AgentState& other, double now_s) {
  const auto verdict = coordination::JudgeDuplicate({runner_->state_seq(), incarnation_},
                                                    {other.seq, other.incarnation});
  if (verdict == coordination::DuplicateVerdict::kLeave && MayLeave()) {
    spdlog::error(
        "agent id {} is already in use by another process (incarnation {}, {} states said "
        "against our {}); this process leaves",
        spec_->id, other.incarnation, other.seq, runner_->state_seq());
    return true;
  }
  if (now_s - duplicate_reported_s_ > 5.0) {
    spdlog::error("another process also claims agent id {} (incarnation {}); {}", spec_->id,
                  other.incarnation,
                  verdict == coordination::DuplicateVerdict::kLeave
                      ? "it was here first, but this agent flies on (stop one of the two)"
                      : "it must leave");
    duplicate_reported_s_ = now_s;
  }
  return false;
}

// A sample that speaks for an agent the scenario does not list is rejected and counted (the
// brain would drop it without a word).
bool AgentNode::Listed(AgentId id, const char* topic) {
  if (scenario_.FindAgent(id) != nullptr) return true;
  const std::string why = "agent " + std::to_string(id) + " is not in the scenario";
  spdlog::warn("rejected a {} sample: {}", topic, why);
  rejections_.Note(topic, why);
  return false;
}

// Peers that fly another scenario file: the odd one out leaves, the others reject it.
bool AgentNode::SameScenario(const types::AgentState& peer) {
  using V = coordination::ScenarioAgreement::Verdict;
  const V v = agreement_.Heard(peer.agent_id, peer.scenario_digest, peer.seq, runner_->state_seq());
  if (v == V::kSame) return true;
  if (v == V::kLeave && MayLeave()) {
    spdlog::error(
        "{}: this agent flies scenario {:016x}, but agent {} (and as many peers or more) fly "
        "{:016x}: another file, or another version of it; this process leaves",
        o_.scenario, scenario_.digest, peer.agent_id, peer.scenario_digest);
    leave_code_ = app::kExitUsage;
    return false;
  }
  const std::string why =
      "agent " + std::to_string(peer.agent_id) + " flies another scenario (digest " +
      app::DigestHex(peer.scenario_digest) + ", ours " + app::DigestHex(scenario_.digest) + ")";
  spdlog::warn("rejected a {} sample: {}", topics::State::kName, why);
  rejections_.Note(topics::State::kName, why);
  return false;
}

// A sample the screen does not believe is rejected like one the validator refused.
template <typename Sample, typename... Writer>
bool AgentNode::Screened(const Sample& sample, const char* topic, const Writer&... writer) {
  screen_.SetOwnTerm(runner_->brain().election().term());
  const std::optional<std::string> why = screen_.Check(sample, writer...);
  if (!why) return true;
  spdlog::warn("rejected a {} sample: {}", topic, *why);
  rejections_.Note(topic, *why);
  return false;
}

// --- Speaking --------------------------------------------------------------------------------

void AgentNode::Publish() {
  if (muted_) {  // a comms fault: the radio says nothing
    out_.Clear();
    return;
  }
  for (const auto& m : out_.election) election_w_->Write(m);
  for (const auto& m : out_.allocation) allocation_w_->Write(m);
  for (const auto& m : out_.coverage) coverage_w_->Write(m);
  for (const auto& m : out_.detection) detection_w_->Write(m);
  for (const auto& m : out_.rescue) rescue_w_->Write(m);
  for (const auto& e : out_.event) {
    event_w_->Write(e);
    const auto level = e.severity == types::Severity::kAlarm     ? spdlog::level::err
                       : e.severity == types::Severity::kWarning ? spdlog::level::warn
                                                                 : spdlog::level::info;
    spdlog::log(level, "t={:.1f} s {}: {}", e.mission_time_s, e.code, e.text);
  }
  out_.Clear();
}

void AgentNode::Answer(const types::MissionCommand& c,
                       bool accepted,
                       const std::string& reason,
                       double t) {
  types::CommandAck ack{spec_->id, c.command_id, accepted, reason.substr(0, 128), t};
  answered_[c.command_id] = ack;
  if (!muted_) ack_w_->Write(ack);
  spdlog::log(accepted ? spdlog::level::info : spdlog::level::warn,
              "t={:.1f} s command {} ({}) {}{}{}", t, c.command_id, types::ToString(c.kind),
              accepted ? "accepted" : "refused", reason.empty() ? "" : ": ", reason);
}

void AgentNode::OnCommand(const types::MissionCommand& c) {
  if (c.target_id != spec_->id && c.target_id != types::kNoAgent) return;
  const double t = clock_ ? clock_->Now() : 0.0;
  if (const auto it = answered_.find(c.command_id); it != answered_.end()) {
    if (!muted_) ack_w_->Write(it->second);  // the ground station repeats until it hears us
    return;
  }
  if (c.kind == types::CommandKind::kStart) {
    StartOnCommand(c, t);
    return;
  }
  if (!clock_) {
    Answer(c, false, "the mission has not started", t);
    return;
  }
  const brain::CommandReply r = runner_->OnCommand(c, t, &out_);
  Answer(c, r.accepted, r.reason, t);
}

// The start command sets the mission clock once; its repeats are answered alike.
void AgentNode::StartOnCommand(const types::MissionCommand& c, double t) {
  // The reader refused a start without an epoch or with a time scale out of range: this is
  // the same rule (types::ValidTimeScale) for a command that reached us another way.
  if (c.epoch_unix_ns <= 0 || !types::ValidTimeScale(c.time_scale)) {
    Answer(c, false, "start needs an epoch and a time scale in [0.01, 1000]", t);
  } else if (!clock_) {
    if (c.time_scale != scenario_.time_scale) {
      scenario_.time_scale = c.time_scale;
      runner_->SetTimeScale(c.time_scale);
    }
    clock_ = app::MissionClock{c.epoch_unix_ns, c.time_scale};
    Answer(c, true, "", clock_->Now());
    spdlog::info("mission started by command {}: time scale {}, mission time now {:.1f} s",
                 c.command_id, c.time_scale, clock_->Now());
  } else if (clock_->epoch_unix_ns == c.epoch_unix_ns && clock_->time_scale == c.time_scale) {
    Answer(c, true, "already started", t);
  } else {
    Answer(c, false, "already started with another epoch or time scale", t);
  }
}

// Rejections since the last report, on swarm/event: the operator learns someone sends
// what the swarm does not believe, without one event per sample.
void AgentNode::ReportRejections(double now_s, double t) {
  for (const comms::RejectionSummary& r : rejections_.Due(now_s)) {
    types::Event ev;
    ev.source_id = spec_->id;
    ev.seq = ++edge_events_;
    ev.mission_time_s = t;
    ev.severity = types::Severity::kWarning;
    ev.code = "sample_rejected";
    ev.text = r.Text();
    if (!muted_) event_w_->Write(ev);
  }
}

// Discovery, reported once: when this agent's state reader has matched every peer's writer.
void AgentNode::CheckMatched(double now_s) {
  if (all_matched_ || now_s < next_match_check_s_) return;
  next_match_check_s_ = now_s + 0.1;
  if (state_r_->matched_writers() - 1 >= peers_) {  // our own writer is matched too
    all_matched_ = true;
    spdlog::info("discovery: all {} peers' state writers matched {:.2f} s after start", peers_,
                 now_s - started_s_);
  }
}

void AgentNode::TakeAuthenticationFailures() {
  for (const std::string& who : node_->TakeAuthenticationFailures()) {
    const std::string why = "participant " + who +
                            " failed to authenticate (another CA, or "
                            "an identity revoked or expired)";
    spdlog::warn("{}", why);
    rejections_.Note("authentication", why);
  }
}

// --- The loop --------------------------------------------------------------------------------

std::optional<int> AgentNode::Step(double now_s) {
  CheckMatched(now_s);
  TakeAuthenticationFailures();
  state_r_->PollSilence();  // peers silent for the lease: WriterLost in the inbox
  if (!clock_) {
    if (auto code = StepWaiting(now_s)) return code;
    if (!clock_) return std::nullopt;
    next_s_ = app::MonotonicNowS();
  }
  const double t = clock_->Now();
  const bool was_muted = muted_;
  muted_ = runner_->CommsMuted(t);
  if (muted_ != was_muted) {
    spdlog::warn("t={:.1f} s comms fault: radio {}", t, muted_ ? "silent" : "back");
  }
  for (Heard& h : inbox_.Drain()) {
    if (muted_ && !std::holds_alternative<types::FaultCommand>(h)) continue;  // hears nothing
    if (auto code = Hear(h, now_s, t)) return code;
  }
  runner_->AdvanceTo(t, &out_, max_steps_);
  Publish();
  ReportRejections(now_s, t);
  Speak(now_s, t);
  return std::nullopt;
}

// Waiting for the start command: heartbeats, commands, and nothing else moves.
std::optional<int> AgentNode::StepWaiting(double now_s) {
  for (Heard& h : inbox_.Drain()) {
    if (auto* c = std::get_if<types::MissionCommand>(&h)) OnCommand(*c);
    if (auto* rj = std::get_if<Rejected>(&h)) rejections_.Note(rj->topic, rj->why);
    // The screen learns every agent's term before the start, and judges what it hears.
    if (auto* s = std::get_if<StateIn>(&h); s && s->state.agent_id != spec_->id) {
      if (Listed(s->state.agent_id, topics::State::kName) && SameScenario(s->state)) {
        Screened(s->state, topics::State::kName, s->writer);
      }
      if (leave_code_) return leave_code_;
    } else if (s && s->state.incarnation != incarnation_ && IsDuplicate(s->state, now_s)) {
      return app::kExitUsage;
    }
    if (auto* e = std::get_if<ElectionIn>(&h); e && e->message.sender_id != spec_->id) {
      Screened(e->message, topics::Election::kName, e->writer);
    }
  }
  ReportRejections(now_s, 0.0);
  if (!clock_ && now_s >= next_waiting_state_s_) {
    state_w_->Write(runner_->WaitingState());
    next_waiting_state_s_ = now_s + config_.timing.state_period_s;
  }
  return std::nullopt;
}

std::optional<int> AgentNode::HearState(const StateIn& s, double now_s, double t) {
  if (s.state.agent_id == spec_->id) {
    if (s.state.incarnation == incarnation_) return std::nullopt;  // our own sample
    if (IsDuplicate(s.state, now_s)) return app::kExitUsage;
    return std::nullopt;
  }
  if (!Listed(s.state.agent_id, topics::State::kName)) return std::nullopt;
  if (!SameScenario(s.state)) return leave_code_;
  if (!Screened(s.state, topics::State::kName, s.writer)) return std::nullopt;
  writer_agent_[s.writer] = s.state.agent_id;
  runner_->brain().OnState(s.state, t, &out_);
  return std::nullopt;
}

// One thing heard, judged and handed to the brain.
std::optional<int> AgentNode::Hear(Heard& h, double now_s, double t) {
  brain::Brain& b = runner_->brain();
  if (auto* rj = std::get_if<Rejected>(&h)) {
    rejections_.Note(rj->topic, rj->why);
  } else if (auto* s = std::get_if<StateIn>(&h)) {
    return HearState(*s, now_s, t);
  } else if (auto* l = std::get_if<WriterLost>(&h)) {
    const auto it = writer_agent_.find(l->writer);
    if (it != writer_agent_.end()) b.OnPeerLost(it->second, t, &out_);
  } else if (auto* e = std::get_if<ElectionIn>(&h)) {
    if (e->message.sender_id != spec_->id &&
        Listed(e->message.sender_id, topics::Election::kName) &&
        Screened(e->message, topics::Election::kName, e->writer)) {
      b.OnElection(e->message, t, &out_);
    }
  } else if (auto* a = std::get_if<types::Allocation>(&h)) {
    if (Listed(a->issuer_id, topics::AllocationTopic::kName) &&
        Screened(*a, topics::AllocationTopic::kName)) {
      b.OnAllocation(*a, t, &out_);
    }
  } else if (auto* c = std::get_if<types::CoverageState>(&h)) {
    if (c->agent_id != spec_->id && Listed(c->agent_id, topics::Coverage::kName)) {
      b.OnCoverage(*c, t);
    }
  } else if (auto* d = std::get_if<DetectionIn>(&h)) {
    if (!Listed(d->detection.reporter_id, topics::DetectionTopic::kName)) return std::nullopt;
    if (detection_quota_.Admit(d->writer, d->detection.detection_id, now_s)) {
      b.OnDetection(d->detection, t);
    } else {
      rejections_.Note(topics::DetectionTopic::kName, detection_quota_.Refusal());
    }
  } else if (auto* k = std::get_if<types::DetectionAck>(&h)) {
    b.OnDetectionAck(*k, t);
  } else if (auto* r = std::get_if<types::RescueTask>(&h)) {
    b.OnRescue(*r, t, &out_);
  } else if (auto* mc = std::get_if<types::MissionCommand>(&h)) {
    OnCommand(*mc);
  } else if (auto* f = std::get_if<types::FaultCommand>(&h)) {
    HearFault(*f, t);
  }
  return std::nullopt;
}

void AgentNode::HearFault(const types::FaultCommand& f, double t) {
  if (f.target_id != spec_->id && f.target_id != types::kNoAgent) return;
  // Injectors send a fault again until it is answered: taken once, answered again.
  if (const auto it = faults_answered_.find(f.fault_id); it != faults_answered_.end()) {
    if (!muted_) ack_w_->Write(it->second);
    return;
  }
  types::Event ev;
  ev.source_id = spec_->id;
  ev.seq = ++edge_events_;
  ev.mission_time_s = t;
  const std::string what =
      std::string(types::ToString(f.kind)) + " fault " + std::to_string(f.fault_id);
  std::string refusal;
  if (!o_.accept_faults && !scenario_.fault_injection) {
    refusal = "this mission takes no faults (no --accept-faults, no fault_injection)";
  } else if (!runner_->AddFault(f)) {
    refusal = "no motor " + std::to_string(f.index);
  }
  ev.severity = types::Severity::kWarning;
  ev.code = refusal.empty() ? "fault_accepted" : "fault_refused";
  ev.text = refusal.empty() ? what + " accepted (magnitude " + std::to_string(f.magnitude) +
                                  ", from " + std::to_string(f.start_mission_s) + " s)"
                            : what + " refused: " + refusal;
  out_.event.push_back(ev);
  // Acknowledged like a command, under its fault id, for the console that sent it.
  const types::CommandAck fault_ack{spec_->id, f.fault_id, refusal.empty(), refusal.substr(0, 128),
                                    t};
  faults_answered_[f.fault_id] = fault_ack;
  if (!muted_) ack_w_->Write(fault_ack);
}

// The heartbeat when due (with a line in the log at each change of mode), and a word when
// physics cannot keep up.
void AgentNode::Speak(double now_s, double t) {
  const double lag_s = t - runner_->time_s();
  if (lag_s > 1.0 && now_s - lag_reported_s_ > 10.0) {
    spdlog::warn("physics is {:.1f} mission s behind: the machine cannot keep time scale {}", lag_s,
                 scenario_.time_scale);
    lag_reported_s_ = now_s;
  }
  if (!runner_->StateDue(t)) return;
  const types::AgentState s = runner_->MakeState(t);
  if (!muted_ && !state_w_->Write(s)) spdlog::warn("state sample {} not written", s.seq);
  if (s.mode != last_mode_) {
    spdlog::info("t={:.1f} s mode {} at ({:.0f}, {:.0f}, {:.0f}) m, battery {:.0f} %", t,
                 types::ToString(s.mode), s.p_W.x(), s.p_W.y(), s.p_W.z(), 100.0 * s.battery_soc);
    last_mode_ = s.mode;
  }
}

double AgentNode::NextStepS(double now_s) {
  if (!clock_) return now_s + kLoopPeriodS;
  next_s_ += kLoopPeriodS;
  if (next_s_ < now_s) next_s_ = now_s;  // we fell behind: skip, do not burst
  return next_s_;
}

int AgentNode::Shutdown() {
  app::ExitIfTeardownHangs(5.0, app::kExitOk);
  spdlog::info("agent {} stopping on signal {} at mission time {:.1f} s, mode {}", spec_->id,
               app::StopSignal(), clock_ ? clock_->Now() : 0.0,
               types::ToString(runner_->brain().mode()));
  return app::kExitOk;
}

}  // namespace swarm::agent
