#include "console_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::gs {

namespace {

using types::Severity;

constexpr double kLowBattery = 0.25;  // the agents hand their task back below this
constexpr double kAssociationM = 15.0;

std::string Id(types::AgentId id) { return "agent " + std::to_string(id); }

}  // namespace

const char* ToString(Outcome o) {
  switch (o) {
    case Outcome::kPending:
      return "pending";
    case Outcome::kDone:
      return "done";
    case Outcome::kFailed:
      return "failed";
    case Outcome::kTimedOut:
      return "timed out";
  }
  return "?";
}

Outcome TrackedCommand::Overall() const {
  bool pending = false, timed_out = false;
  for (const auto& [agent, a] : targets) {
    if (a.outcome == Outcome::kFailed) return Outcome::kFailed;
    pending = pending || a.outcome == Outcome::kPending;
    timed_out = timed_out || a.outcome == Outcome::kTimedOut;
  }
  if (pending) return Outcome::kPending;
  return timed_out ? Outcome::kTimedOut : Outcome::kDone;
}

ConsoleModel::ConsoleModel(const mission::Scenario& scenario,
                           const coordination::MembershipParams& membership,
                           double command_timeout_s)
    : scenario_(scenario),
      command_timeout_s_(command_timeout_s),
      roster_(scenario, membership),
      tracker_(scenario) {}

void ConsoleModel::Raise(double now_s,
                         double mission_t,
                         Severity sev,
                         const std::string& kind,
                         types::AgentId source,
                         const std::string& text) {
  alerts_.push_back({now_s, mission_t, sev, kind, source, text});
  while (alerts_.size() > kMaxAlerts) alerts_.pop_front();
}

void ConsoleModel::OnState(const types::AgentState& s, double now_s) {
  if (scenario_.FindAgent(s.agent_id) == nullptr) {
    OnRejected("swarm/state", "agent id " + std::to_string(s.agent_id) + " is not in the scenario",
               now_s);
    return;
  }
  const std::size_t known = roster_.last().count(s.agent_id);
  const auto before = known ? roster_.last().at(s.agent_id).seq : 0u;
  roster_.OnState(s, now_s, &pending_events_);
  const auto it = roster_.last().find(s.agent_id);
  if (it == roster_.last().end() ||
      (known && it->second.seq == before && it->second.incarnation == s.incarnation)) {
    return;  // stale or duplicate: the membership kept the newer one
  }
  tracker_.OnState(s);
  mission_time_s_ = std::max(mission_time_s_, s.mission_time_s);
  // Track: a point every few metres.
  auto& track = tracks_[s.agent_id];
  const Eigen::Vector2d p = s.p_W.head<2>();
  if (p.allFinite() && (track.empty() || (track.back() - p).norm() >= kTrackStepM)) {
    track.push_back(p);
    if (track.size() > kMaxTrackPoints) {
      // Thin the older half: keep every other point.
      std::vector<Eigen::Vector2d> thin;
      for (std::size_t k = 0; k < track.size(); ++k) {
        if (k >= track.size() / 2 || k % 2 == 0) thin.push_back(track[k]);
      }
      track = std::move(thin);
    }
  }
  // Low battery, once per agent until it recovers (a battery swap).
  bool& low = low_battery_[s.agent_id];
  if (std::isfinite(s.battery_soc)) {
    if (!low && s.battery_soc < kLowBattery && s.mode != types::Mode::kIdle) {
      low = true;
      Raise(
          now_s, s.mission_time_s, Severity::kWarning, "low_battery", s.agent_id,
          Id(s.agent_id) + " battery " + std::to_string(std::lround(100.0 * s.battery_soc)) + " %");
    } else if (low && s.battery_soc > kLowBattery + 0.1) {
      low = false;
    }
  }
  if (tracker_.leader() != leader_ || tracker_.term() != term_) {
    const bool had = leader_ != types::kNoAgent;
    leader_ = tracker_.leader();
    term_ = tracker_.term();
    if (leader_ != types::kNoAgent) {
      Raise(now_s, s.mission_time_s, had ? Severity::kWarning : Severity::kInfo, "leader", leader_,
            Id(leader_) + " leads term " + std::to_string(term_));
    }
  }
}

void ConsoleModel::OnCoverage(const types::CoverageState& c, double) {
  tracker_.OnCoverage(c);
  // Per agent, what its last snapshot knew swept (a window tells only its recent sweeps).
  if (c.cols == 0 || c.rows == 0 || !c.IsSnapshot()) return;
  std::size_t swept = 0;
  for (auto byte : c.swept_bits) swept += static_cast<std::size_t>(__builtin_popcount(byte));
  coverage_by_agent_[c.agent_id] =
      std::min(1.0, static_cast<double>(swept) / (static_cast<double>(c.cols) * c.rows));
}

bool ConsoleModel::OnDetection(const types::Detection& d, double now_s) {
  const bool fresh = tracker_.OnDetection(d);
  if (fresh) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "survivor confirmed by agent %u at (%.0f, %.0f): P = %.2f after %u looks%s",
                  d.reporter_id, d.p_W.x(), d.p_W.y(), d.confidence, d.looks,
                  d.relay_id != types::kNoAgent
                      ? (", relayed by " + std::to_string(d.relay_id)).c_str()
                      : "");
    Raise(now_s, d.mission_time_s, Severity::kInfo, "confirmation", d.reporter_id, text);
  }
  return fresh;
}

void ConsoleModel::OnRescue(const types::RescueTask& r, double now_s) {
  tracker_.OnRescue(r);
  const auto& task = tracker_.tasks().at(r.task_id);
  auto [it, first] = task_status_.try_emplace(task.task_id, task.status);
  if (!first && it->second == task.status) return;
  it->second = task.status;
  const std::string what = "task " + std::to_string(task.task_id) + " (" +
                           std::to_string(task.detection_ids.size()) + " survivor(s))";
  switch (task.status) {
    case types::RescueStatus::kDispatched:
      Raise(now_s, task.mission_time_s, Severity::kInfo, "rescue_dispatched", task.rescuer_id,
            what + " dispatched to " + Id(task.rescuer_id));
      break;
    case types::RescueStatus::kDelivered:
      Raise(now_s, task.mission_time_s, Severity::kInfo, "rescue_delivered", task.rescuer_id,
            what + " delivered by " + Id(task.rescuer_id));
      break;
    case types::RescueStatus::kAborted:
      Raise(now_s, task.mission_time_s, Severity::kWarning, "rescue_aborted", task.rescuer_id,
            what + " aborted by " + Id(task.rescuer_id));
      break;
    default:
      break;
  }
}

void ConsoleModel::OnEvent(const types::Event& e, double now_s) {
  tracker_.OnEvent(e);
  // What the console raises from other samples is not repeated from the agents' events.
  if (e.code == "leader" || e.code == "low_battery" || e.code == "detection" ||
      e.code == "rescue_delivered" || e.code == "rescue_dispatched" ||
      e.code == "rescue_en_route" || e.code == "rescue_arrived") {
    return;
  }
  std::string kind = e.code;
  if (e.code == "candidate") {
    kind = "detection";
    if (e.p_W.head<2>().allFinite()) {
      const Eigen::Vector2d p = e.p_W.head<2>();
      const bool known = std::any_of(sightings_.begin(), sightings_.end(), [&](const auto& q) {
        return (q - p).norm() <= kAssociationM;
      });
      if (!known) sightings_.push_back(p);
    }
  }
  Raise(now_s, e.mission_time_s, e.severity, kind, e.source_id, e.text);
}

void ConsoleModel::OnCommandAck(const types::CommandAck& a, double now_s) {
  const auto it = commands_.find(a.command_id);
  if (it == commands_.end()) {
    // Not ours: another console or tool commands the swarm (or injects faults). The operator
    // should know; once per command id.
    if (foreign_acks_.insert(a.command_id).second) {
      Raise(now_s, a.mission_time_s, Severity::kWarning, "foreign_command", a.agent_id,
            Id(a.agent_id) + " answered command or fault " + std::to_string(a.command_id) +
                " that this ground station never sent (" + (a.accepted ? "accepted" : "refused") +
                "): another console or tool is commanding the swarm");
    }
    return;
  }
  const auto t = it->second.targets.find(a.agent_id);
  if (t == it->second.targets.end()) return;
  const Outcome before = it->second.Overall();
  // A late answer still counts: an agent that timed out but then answered did act on it.
  if (t->second.outcome == Outcome::kPending || t->second.outcome == Outcome::kTimedOut) {
    t->second.outcome = a.accepted ? Outcome::kDone : Outcome::kFailed;
    t->second.reason = a.reason;
  }
  const Outcome after = it->second.Overall();
  if (after == before) return;
  if (after == Outcome::kFailed) {
    Raise(now_s, a.mission_time_s, Severity::kWarning, "command_failed", a.agent_id,
          "command " + it->second.label + " refused by " + Id(a.agent_id) +
              (a.reason.empty() ? "" : ": " + a.reason));
  } else if (after == Outcome::kDone) {
    Raise(now_s, a.mission_time_s, Severity::kInfo, "command_done", types::kNoAgent,
          "command " + it->second.label + " done");
  }
}

void ConsoleModel::OnTransportLost(types::AgentId id, double now_s) {
  roster_.OnTransportLost(id, now_s, &pending_events_);
}

void ConsoleModel::OnRejected(const std::string& topic, const std::string& why, double now_s) {
  const std::uint64_t n = ++rejected_[topic];
  // The first of a topic, then every hundredth: a hostile flood must not bury the feed.
  if (n == 1 || n % 100 == 0) {
    Raise(now_s, std::numeric_limits<double>::quiet_NaN(), Severity::kWarning, "rejected",
          types::kNoAgent,
          "rejected " + topic + " sample (" + std::to_string(n) + " so far): " + why);
  }
}

void ConsoleModel::OnScenarioMismatch(types::AgentId id, const std::string& why, double now_s) {
  if (!mismatched_.insert(id).second) return;
  Raise(now_s, std::numeric_limits<double>::quiet_NaN(), Severity::kAlarm, "scenario_mismatch", id,
        why + ": its samples are rejected; restart it with this mission's file");
}

std::uint64_t ConsoleModel::RejectedTotal() const {
  std::uint64_t n = 0;
  for (const auto& [topic, k] : rejected_) n += k;
  return n;
}

void ConsoleModel::HandleMember(const std::vector<coordination::MemberEvent>& events,
                                double now_s) {
  using Kind = coordination::MemberEvent::Kind;
  for (const auto& e : events) {
    switch (e.kind) {
      case Kind::kLost:
        tracker_.SetGone(e.id, true);
        Raise(now_s, mission_time_s_, Severity::kAlarm, "agent_lost", e.id,
              Id(e.id) + " lost: not heard for " +
                  std::to_string(
                      std::lround(now_s - roster_.membership().members().at(e.id).last_heard_s)) +
                  " s");
        break;
      case Kind::kFailed:
        tracker_.SetGone(e.id, true);
        Raise(now_s, mission_time_s_, Severity::kAlarm, "agent_failed", e.id,
              Id(e.id) + " announced its failure");
        break;
      case Kind::kRejoined:
      case Kind::kRestarted:
        tracker_.SetGone(e.id, false);
        Raise(now_s, mission_time_s_, Severity::kInfo, "agent_back", e.id,
              Id(e.id) + (e.kind == Kind::kRestarted ? " restarted" : " heard again"));
        break;
      case Kind::kJoined:
        Raise(now_s, mission_time_s_, Severity::kInfo, "agent_joined", e.id, Id(e.id) + " joined");
        break;
      default:
        break;
    }
  }
}

std::vector<coordination::MemberEvent> ConsoleModel::Tick(double now_s) {
  roster_.Tick(now_s, &pending_events_);
  std::vector<coordination::MemberEvent> events;
  events.swap(pending_events_);
  HandleMember(events, now_s);
  for (auto& [id, c] : commands_) {
    if (now_s - c.sent_s < command_timeout_s_) continue;
    bool changed = false;
    for (auto& [agent, a] : c.targets) {
      if (a.outcome != Outcome::kPending) continue;
      a.outcome = Outcome::kTimedOut;
      a.reason = "no answer in " + std::to_string(std::lround(command_timeout_s_)) + " s";
      changed = true;
    }
    if (changed && c.Overall() == Outcome::kTimedOut) {
      std::string silent;
      for (const auto& [agent, a] : c.targets) {
        if (a.outcome == Outcome::kTimedOut) silent += (silent.empty() ? "" : ", ") + Id(agent);
      }
      Raise(now_s, mission_time_s_, Severity::kWarning, "command_failed", types::kNoAgent,
            "command " + c.label + " timed out: no answer from " + silent);
    }
  }
  return events;
}

void ConsoleModel::CommandSent(std::uint64_t id,
                               const std::string& label,
                               const std::vector<types::AgentId>& targets,
                               double now_s) {
  TrackedCommand c;
  c.id = id;
  c.label = label;
  c.sent_s = now_s;
  for (auto t : targets) c.targets[t] = {};
  commands_[id] = std::move(c);
}

std::vector<types::AgentId> ConsoleModel::LiveAgents() const {
  std::vector<types::AgentId> out;
  for (const auto& a : scenario_.agents) {
    const auto m = roster_.membership().members().find(a.id);
    if (m == roster_.membership().members().end()) continue;
    if (m->second.status == coordination::MemberStatus::kAlive ||
        m->second.status == coordination::MemberStatus::kSuspected) {
      out.push_back(a.id);
    }
  }
  return out;
}

std::vector<RosterRow> ConsoleModel::Rows(double now_s) const {
  std::vector<RosterRow> rows;
  for (const auto& spec : scenario_.agents) {
    RosterRow r;
    r.id = spec.id;
    r.role = spec.role;
    const auto m = roster_.membership().members().find(spec.id);
    const auto s = roster_.last().find(spec.id);
    if (m == roster_.membership().members().end() || s == roster_.last().end()) {
      r.task = "never heard";
      rows.push_back(r);
      continue;
    }
    r.heard = true;
    r.status = m->second.status;
    r.state = s->second;
    r.link_age_s = now_s - m->second.last_heard_s;
    const Eigen::Vector3d v = r.state.v_W;
    r.speed_m_s = v.allFinite() ? v.norm() : 0.0;
    if (r.speed_m_s > 0.5) {
      r.heading_rad = std::atan2(v.y(), v.x());
    } else {
      const Eigen::Quaterniond q = r.state.q_WB;
      const Eigen::Vector3d fwd = q * Eigen::Vector3d::UnitX();
      r.heading_rad = std::atan2(fwd.y(), fwd.x());
    }
    r.leader = r.state.leader_id == spec.id && tracker_.leader() == spec.id;
    // The task: a rescuer's open task and how far along it is; a searcher's share of the
    // area swept in its view.
    if (spec.role == types::Role::kRescue) {
      const types::RescueTask* open = nullptr;
      for (const auto& [id, task] : tracker_.tasks()) {
        if (task.rescuer_id != spec.id) continue;
        if (task.status == types::RescueStatus::kDelivered ||
            task.status == types::RescueStatus::kAborted) {
          continue;
        }
        open = &task;
      }
      if (open == nullptr) {
        r.task = "standby";
      } else {
        r.task = "task " + std::to_string(open->task_id) + " " + types::ToString(open->status);
        const double d = (r.state.p_W.head<2>() - open->center_W).norm();
        const auto home = spec.start_W.head<2>();
        const double total = (open->center_W - home).norm();
        if (open->status == types::RescueStatus::kArrived) {
          r.progress = 1.0;
        } else if (total > 1.0 && std::isfinite(d)) {
          r.progress = std::clamp(1.0 - d / total, 0.0, 1.0);
        } else {
          r.progress = 0.0;
        }
      }
    } else {
      const auto c = coverage_by_agent_.find(spec.id);
      if (c != coverage_by_agent_.end()) r.progress = c->second;
      switch (r.state.mode) {
        case types::Mode::kIdle:
          r.task = "waiting";
          break;
        case types::Mode::kReturnToBase:
        case types::Mode::kLanding:
          r.task = "home";
          break;
        case types::Mode::kLanded:
          r.task = "landed";
          break;
        case types::Mode::kFailed:
          r.task = "failed";
          r.progress = -1.0;
          break;
        default:
          r.task = "search, alloc v" + std::to_string(r.state.allocation_version);
          break;
      }
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace swarm::gs
