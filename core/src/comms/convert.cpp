// IDL <-> core conversions. Every FromIdl treats its input as untrusted.
#include "swarm/comms/convert.hpp"

#include <cmath>

namespace swarm::comms {
namespace {

// Bounds from idl/swarm.idl; the generated code does not enforce them.
constexpr std::size_t kMaxVertices = 256;
constexpr std::size_t kMaxRegions = 16;
constexpr std::size_t kMaxAssignments = 128;
constexpr std::size_t kMaxCoverageBytes = 131072;
constexpr std::size_t kMaxRescueDetections = 64;
// Bounded strings: the generated code cuts a longer string to its bound on receipt, so a string
// that reaches its bound may have been cut and is refused; senders stay one below.
constexpr std::size_t kEventCodeBound = 32;
constexpr std::size_t kEventTextBound = 256;
constexpr std::size_t kAckReasonBound = 128;

bool Fail(std::string* why, const std::string& reason) {
  if (why) *why = reason;
  return false;
}

template <typename E>
bool EnumInRange(E value, E last) {
  return static_cast<std::uint32_t>(value) <= static_cast<std::uint32_t>(last);
}

bool Finite(const double* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

std::string TermTooHigh(std::uint32_t term) {
  return "term " + std::to_string(term) + " at or above the bound " +
         std::to_string(types::kMaxTerm);
}

bool InUnit(double v) { return v >= 0.0 && v <= 1.0; }

// A string bound for another process's terminal or log: refused when it reached its bound (it may
// have been cut) or holds a control character (an escape sequence rewrites an operator's screen).
bool TextProblem(const std::string& text, std::size_t bound, const char* field, std::string* why) {
  if (text.size() >= bound) {
    return !Fail(why, std::string(field) + " reaches its " + std::to_string(bound) +
                          "-character bound (a longer one is cut on receipt)");
  }
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
      return !Fail(why, std::string(field) + " holds a control character");
    }
  }
  return false;
}

// Event codes are machine-readable: lowercase letters, digits and '_'.
bool IsCode(const std::string& code) {
  for (const char c : code) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return !code.empty();
}

std::array<double, 3> ToArray(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
std::array<double, 2> ToArray(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

msg::Region ToIdlRegion(const types::Region& in) {
  msg::Region out;
  out.vertices_enu_m().reserve(in.vertices_W.size());
  for (const auto& v : in.vertices_W) {
    msg::Point2 p;
    p.x_m(v.x());
    p.y_m(v.y());
    out.vertices_enu_m().push_back(p);
  }
  return out;
}

// An empty region is valid (a command without a region); a non-empty one needs 3+ vertices.
bool FromIdlRegion(const msg::Region& in, types::Region* out, std::string* why) {
  const auto& vs = in.vertices_enu_m();
  if (vs.size() > kMaxVertices) return Fail(why, "region has more than 256 vertices");
  if (!vs.empty() && vs.size() < 3) return Fail(why, "region has fewer than 3 vertices");
  out->vertices_W.clear();
  out->vertices_W.reserve(vs.size());
  for (const auto& p : vs) {
    if (!std::isfinite(p.x_m()) || !std::isfinite(p.y_m())) {
      return Fail(why, "region vertex is not finite");
    }
    out->vertices_W.emplace_back(p.x_m(), p.y_m());
  }
  return true;
}

}  // namespace

msg::AgentState ToIdl(const types::AgentState& in) {
  msg::AgentState out;
  out.agent_id(in.agent_id);
  out.incarnation(in.incarnation);
  out.seq(in.seq);
  out.mission_time_s(in.mission_time_s);
  out.agent_role(static_cast<msg::Role>(in.role));
  out.flight_mode(static_cast<msg::Mode>(in.mode));
  out.pos_enu_m(ToArray(in.p_W));
  out.vel_enu_m_s(ToArray(in.v_W));
  out.att_q_wb({in.q_WB.w(), in.q_WB.x(), in.q_WB.y(), in.q_WB.z()});
  out.battery_soc(in.battery_soc);
  out.battery_voltage_v(in.battery_voltage_v);
  out.health(in.health);
  out.term(in.term);
  out.leader_id(in.leader_id);
  out.allocation_version(in.allocation_version);
  out.unacked_reports(in.unacked_reports);
  out.scenario_digest(in.scenario_digest);
  out.onward_vel_enu_m_s(ToArray(in.onward_v_W));
  return out;
}

bool FromIdl(const msg::AgentState& in, types::AgentState* out, std::string* why) {
  if (in.agent_id() == types::kNoAgent) return Fail(why, "agent_id is 0");
  if (!EnumInRange(in.agent_role(), msg::ROLE_RESCUE)) return Fail(why, "agent_role out of range");
  if (!EnumInRange(in.flight_mode(), msg::MODE_HOLD)) return Fail(why, "flight_mode out of range");
  if (!std::isfinite(in.mission_time_s())) return Fail(why, "mission_time_s is not finite");
  if (!Finite(in.pos_enu_m().data(), 3)) return Fail(why, "pos_enu_m is not finite");
  if (!Finite(in.vel_enu_m_s().data(), 3)) return Fail(why, "vel_enu_m_s is not finite");
  if (!Finite(in.onward_vel_enu_m_s().data(), 3)) {
    return Fail(why, "onward_vel_enu_m_s is not finite");
  }
  const auto& q = in.att_q_wb();
  if (!Finite(q.data(), 4)) return Fail(why, "att_q_wb is not finite");
  const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(qn - 1.0) > 1e-3) return Fail(why, "att_q_wb is not a unit quaternion");
  // NaN is "not simulated / unknown" for the battery (charge and voltage); anything else must
  // be in range.
  if (!std::isnan(in.battery_soc()) && !InUnit(in.battery_soc())) {
    return Fail(why, "battery_soc outside [0, 1]");
  }
  if (std::isinf(in.battery_voltage_v()) || in.battery_voltage_v() < 0.0) {
    return Fail(why, "battery_voltage_v is negative or infinite");
  }
  if (!InUnit(in.health())) return Fail(why, "health outside [0, 1]");
  if (in.term() >= types::kMaxTerm) return Fail(why, TermTooHigh(in.term()));
  out->agent_id = in.agent_id();
  out->incarnation = in.incarnation();
  out->seq = in.seq();
  out->mission_time_s = in.mission_time_s();
  out->role = static_cast<types::Role>(in.agent_role());
  out->mode = static_cast<types::Mode>(in.flight_mode());
  out->p_W = Eigen::Vector3d(in.pos_enu_m()[0], in.pos_enu_m()[1], in.pos_enu_m()[2]);
  out->v_W = Eigen::Vector3d(in.vel_enu_m_s()[0], in.vel_enu_m_s()[1], in.vel_enu_m_s()[2]);
  out->q_WB = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  out->battery_soc = in.battery_soc();
  out->battery_voltage_v = in.battery_voltage_v();
  out->health = in.health();
  out->term = in.term();
  out->leader_id = in.leader_id();
  out->allocation_version = in.allocation_version();
  out->unacked_reports = in.unacked_reports();
  out->scenario_digest = in.scenario_digest();
  const auto& onward = in.onward_vel_enu_m_s();
  out->onward_v_W = Eigen::Vector3d(onward[0], onward[1], onward[2]);
  return true;
}

msg::ElectionMessage ToIdl(const types::ElectionMessage& in) {
  msg::ElectionMessage out;
  out.sender_id(in.sender_id);
  out.kind(static_cast<msg::ElectionKind>(in.kind));
  out.term(in.term);
  out.candidate_id(in.candidate_id);
  out.granted(in.granted);
  out.score(in.score);
  out.mission_time_s(in.mission_time_s);
  return out;
}

bool FromIdl(const msg::ElectionMessage& in, types::ElectionMessage* out, std::string* why) {
  if (in.sender_id() == types::kNoAgent) return Fail(why, "sender_id is 0");
  if (!EnumInRange(in.kind(), msg::ELECTION_PRE_VOTE_REPLY)) return Fail(why, "kind out of range");
  if (in.candidate_id() == types::kNoAgent) return Fail(why, "candidate_id is 0");
  if (!InUnit(in.score())) return Fail(why, "score outside [0, 1]");
  if (!std::isfinite(in.mission_time_s())) return Fail(why, "mission_time_s is not finite");
  if (in.term() >= types::kMaxTerm) return Fail(why, TermTooHigh(in.term()));
  out->sender_id = in.sender_id();
  out->kind = static_cast<types::ElectionKind>(in.kind());
  out->term = in.term();
  out->candidate_id = in.candidate_id();
  out->granted = in.granted();
  out->score = in.score();
  out->mission_time_s = in.mission_time_s();
  return true;
}

msg::Allocation ToIdl(const types::Allocation& in) {
  msg::Allocation out;
  out.issuer_id(in.issuer_id);
  out.term(in.term);
  out.version(in.version);
  out.mission_time_s(in.mission_time_s);
  for (const auto& a : in.assignments) {
    msg::AreaAssignment m;
    m.agent_id(a.agent_id);
    m.pattern(static_cast<msg::SearchPattern>(a.pattern));
    for (const auto& r : a.regions) m.regions().push_back(ToIdlRegion(r));
    out.assignments().push_back(std::move(m));
  }
  return out;
}

bool FromIdl(const msg::Allocation& in, types::Allocation* out, std::string* why) {
  if (in.issuer_id() == types::kNoAgent) return Fail(why, "issuer_id is 0");
  if (!std::isfinite(in.mission_time_s())) return Fail(why, "mission_time_s is not finite");
  if (in.assignments().size() > kMaxAssignments) return Fail(why, "more than 128 assignments");
  if (in.term() >= types::kMaxTerm) return Fail(why, TermTooHigh(in.term()));
  out->issuer_id = in.issuer_id();
  out->term = in.term();
  out->version = in.version();
  out->mission_time_s = in.mission_time_s();
  out->assignments.clear();
  for (const auto& m : in.assignments()) {
    types::AreaAssignment a;
    if (m.agent_id() == types::kNoAgent) return Fail(why, "assignment agent_id is 0");
    if (!EnumInRange(m.pattern(), msg::PATTERN_CONTOUR)) {
      return Fail(why, "assignment pattern out of range");
    }
    if (m.regions().size() > kMaxRegions) return Fail(why, "more than 16 regions");
    a.agent_id = m.agent_id();
    a.pattern = static_cast<types::SearchPattern>(m.pattern());
    for (const auto& r : m.regions()) {
      types::Region region;
      if (!FromIdlRegion(r, &region, why)) return false;
      if (region.vertices_W.empty()) return Fail(why, "assignment region is empty");
      a.regions.push_back(std::move(region));
    }
    out->assignments.push_back(std::move(a));
  }
  return true;
}

msg::CoverageState ToIdl(const types::CoverageState& in) {
  msg::CoverageState out;
  out.agent_id(in.agent_id);
  out.seq(in.seq);
  out.mission_time_s(in.mission_time_s);
  out.origin_enu_m(ToArray(in.origin_W));
  out.cell_size_m(in.cell_size_m);
  out.cols(in.cols);
  out.rows(in.rows);
  out.swept_bits(in.swept_bits);
  out.first_byte(in.first_byte);
  return out;
}

bool FromIdl(const msg::CoverageState& in, types::CoverageState* out, std::string* why) {
  if (in.agent_id() == types::kNoAgent) return Fail(why, "agent_id is 0");
  if (!std::isfinite(in.mission_time_s())) return Fail(why, "mission_time_s is not finite");
  if (!Finite(in.origin_enu_m().data(), 2)) return Fail(why, "origin_enu_m is not finite");
  if (!std::isfinite(in.cell_size_m()) || in.cell_size_m() <= 0.0) {
    return Fail(why, "cell_size_m is not positive");
  }
  const std::uint64_t cells = static_cast<std::uint64_t>(in.cols()) * in.rows();
  if (in.cols() == 0 || in.rows() == 0 || cells > kMaxCoverageBytes * 8) {
    return Fail(why, "grid size out of range");
  }
  if (in.swept_bits().empty()) return Fail(why, "swept_bits is empty");
  if (static_cast<std::uint64_t>(in.first_byte()) + in.swept_bits().size() > (cells + 7) / 8) {
    return Fail(why, "swept_bits run past the bitset of cols * rows");
  }
  out->agent_id = in.agent_id();
  out->seq = in.seq();
  out->mission_time_s = in.mission_time_s();
  out->origin_W = Eigen::Vector2d(in.origin_enu_m()[0], in.origin_enu_m()[1]);
  out->cell_size_m = in.cell_size_m();
  out->cols = in.cols();
  out->rows = in.rows();
  out->swept_bits = in.swept_bits();
  out->first_byte = in.first_byte();
  return true;
}

msg::Detection ToIdl(const types::Detection& in) {
  msg::Detection out;
  out.detection_id(in.detection_id);
  out.reporter_id(in.reporter_id);
  out.relay_id(in.relay_id);
  out.mission_time_s(in.mission_time_s);
  out.pos_enu_m(ToArray(in.p_W));
  out.confidence(in.confidence);
  out.looks(in.looks);
  return out;
}

bool FromIdl(const msg::Detection& in, types::Detection* out, std::string* why) {
  if (in.reporter_id() == types::kNoAgent) return Fail(why, "reporter_id is 0");
  if (types::DetectionReporter(in.detection_id()) != in.reporter_id()) {
    return Fail(why, "detection_id does not belong to reporter_id");
  }
  if (!std::isfinite(in.mission_time_s())) return Fail(why, "mission_time_s is not finite");
  if (!Finite(in.pos_enu_m().data(), 3)) return Fail(why, "pos_enu_m is not finite");
  if (!InUnit(in.confidence())) return Fail(why, "confidence outside [0, 1]");
  if (in.looks() == 0) return Fail(why, "looks is 0");
  out->detection_id = in.detection_id();
  out->reporter_id = in.reporter_id();
  out->relay_id = in.relay_id();
  out->mission_time_s = in.mission_time_s();
  out->p_W = Eigen::Vector3d(in.pos_enu_m()[0], in.pos_enu_m()[1], in.pos_enu_m()[2]);
  out->confidence = in.confidence();
  out->looks = in.looks();
  return true;
}

msg::DetectionAck ToIdl(const types::DetectionAck& in) {
  msg::DetectionAck out;
  out.detection_id(in.detection_id);
  out.acker_id(in.acker_id);
  out.mission_time_s(in.mission_time_s);
  return out;
}

bool FromIdl(const msg::DetectionAck& in, types::DetectionAck* out, std::string* why) {
  if (types::DetectionReporter(in.detection_id()) == types::kNoAgent) {
    return Fail(why, "detection_id names no reporter");
  }
  if (!std::isfinite(in.mission_time_s())) return Fail(why, "mission_time_s is not finite");
  out->detection_id = in.detection_id();
  out->acker_id = in.acker_id();
  out->mission_time_s = in.mission_time_s();
  return true;
}

msg::RescueTask ToIdl(const types::RescueTask& in) {
  msg::RescueTask out;
  out.task_id(in.task_id);
  out.issuer_id(in.issuer_id);
  out.rescuer_id(in.rescuer_id);
  out.term(in.term);
  out.revision(in.revision);
  out.status(static_cast<msg::RescueStatus>(in.status));
  out.mission_time_s(in.mission_time_s);
  out.center_enu_m(ToArray(in.center_W));
  out.radius_m(in.radius_m);
  out.flight_level_m(in.flight_level_m);
  out.detection_ids(in.detection_ids);
  return out;
}

bool FromIdl(const msg::RescueTask& in, types::RescueTask* out, std::string* why) {
  if (in.issuer_id() == types::kNoAgent) return Fail(why, "issuer_id is 0");
  if (in.rescuer_id() == types::kNoAgent) return Fail(why, "rescuer_id is 0");
  if (!EnumInRange(in.status(), msg::RESCUE_ABORTED)) return Fail(why, "status out of range");
  if (!std::isfinite(in.mission_time_s())) return Fail(why, "mission_time_s is not finite");
  if (!Finite(in.center_enu_m().data(), 2)) return Fail(why, "center_enu_m is not finite");
  if (!std::isfinite(in.radius_m()) || in.radius_m() < 0.0) {
    return Fail(why, "radius_m is negative or not finite");
  }
  if (!std::isfinite(in.flight_level_m())) return Fail(why, "flight_level_m is not finite");
  if (in.detection_ids().size() > kMaxRescueDetections) {
    return Fail(why, "more than 64 detection ids");
  }
  if (in.term() >= types::kMaxTerm) return Fail(why, TermTooHigh(in.term()));
  out->task_id = in.task_id();
  out->issuer_id = in.issuer_id();
  out->rescuer_id = in.rescuer_id();
  out->term = in.term();
  out->revision = in.revision();
  out->status = static_cast<types::RescueStatus>(in.status());
  out->mission_time_s = in.mission_time_s();
  out->center_W = Eigen::Vector2d(in.center_enu_m()[0], in.center_enu_m()[1]);
  out->radius_m = in.radius_m();
  out->flight_level_m = in.flight_level_m();
  out->detection_ids = in.detection_ids();
  return true;
}

msg::MissionCommand ToIdl(const types::MissionCommand& in) {
  msg::MissionCommand out;
  out.target_id(in.target_id);
  out.command_id(in.command_id);
  out.kind(static_cast<msg::CommandKind>(in.kind));
  out.epoch_unix_ns(in.epoch_unix_ns);
  out.time_scale(in.time_scale);
  out.retask_region(ToIdlRegion(in.region));
  return out;
}

bool FromIdl(const msg::MissionCommand& in, types::MissionCommand* out, std::string* why) {
  if (!EnumInRange(in.kind(), msg::CMD_RESUME)) return Fail(why, "kind out of range");
  if (in.kind() == msg::CMD_START && in.epoch_unix_ns() <= 0) {
    return Fail(why, "start command without an epoch");
  }
  // Only the start uses it, but no command carries a number that is not one.
  if (!types::ValidTimeScale(in.time_scale())) {  // false for NaN too
    return Fail(why, "time_scale outside [0.01, 1000]");
  }
  types::Region region;
  if (!FromIdlRegion(in.retask_region(), &region, why)) return false;
  if (in.kind() == msg::CMD_RETASK && region.vertices_W.empty()) {
    return Fail(why, "retask command without a region");
  }
  out->target_id = in.target_id();
  out->command_id = in.command_id();
  out->kind = static_cast<types::CommandKind>(in.kind());
  out->epoch_unix_ns = in.epoch_unix_ns();
  out->time_scale = in.time_scale();
  out->region = std::move(region);
  return true;
}

msg::CommandAck ToIdl(const types::CommandAck& in) {
  msg::CommandAck out;
  out.agent_id(in.agent_id);
  out.command_id(in.command_id);
  out.accepted(in.accepted);
  out.reason(in.reason.substr(0, kAckReasonBound - 1));
  out.mission_time_s(in.mission_time_s);
  return out;
}

bool FromIdl(const msg::CommandAck& in, types::CommandAck* out, std::string* why) {
  if (in.agent_id() == types::kNoAgent) return Fail(why, "agent_id is 0");
  if (!std::isfinite(in.mission_time_s())) return Fail(why, "mission_time_s is not finite");
  const std::string reason = in.reason().to_string();
  if (TextProblem(reason, kAckReasonBound, "reason", why)) return false;
  out->agent_id = in.agent_id();
  out->command_id = in.command_id();
  out->accepted = in.accepted();
  out->reason = reason;
  out->mission_time_s = in.mission_time_s();
  return true;
}

msg::FaultCommand ToIdl(const types::FaultCommand& in) {
  msg::FaultCommand out;
  out.target_id(in.target_id);
  out.fault_id(in.fault_id);
  out.kind(static_cast<msg::FaultKind>(in.kind));
  out.index(in.index);
  out.magnitude(in.magnitude);
  out.start_mission_s(in.start_mission_s);
  out.duration_s(in.duration_s);
  return out;
}

bool FromIdl(const msg::FaultCommand& in, types::FaultCommand* out, std::string* why) {
  if (in.target_id() == types::kNoAgent) return Fail(why, "target_id is 0");
  if (!EnumInRange(in.kind(), msg::FAULT_CRASH)) return Fail(why, "kind out of range");
  if (!std::isfinite(in.magnitude()) || in.magnitude() < 0.0) {
    return Fail(why, "magnitude is negative or not finite");
  }
  if (!std::isfinite(in.start_mission_s()) || !std::isfinite(in.duration_s())) {
    return Fail(why, "fault window is not finite");
  }
  if (in.kind() == msg::FAULT_MOTOR && in.index() > 7) return Fail(why, "motor index above 7");
  out->target_id = in.target_id();
  out->fault_id = in.fault_id();
  out->kind = static_cast<types::FaultKind>(in.kind());
  out->index = in.index();
  out->magnitude = in.magnitude();
  out->start_mission_s = in.start_mission_s();
  out->duration_s = in.duration_s();
  return true;
}

msg::Event ToIdl(const types::Event& in) {
  msg::Event out;
  out.source_id(in.source_id);
  out.seq(in.seq);
  out.mission_time_s(in.mission_time_s);
  out.event_severity(static_cast<msg::Severity>(in.severity));
  out.code(in.code.substr(0, kEventCodeBound - 1));
  out.text(in.text.substr(0, kEventTextBound - 1));
  out.pos_enu_m({in.p_W.x(), in.p_W.y(), in.p_W.z()});
  return out;
}

bool FromIdl(const msg::Event& in, types::Event* out, std::string* why) {
  if (!EnumInRange(in.event_severity(), msg::SEVERITY_ALARM)) {
    return Fail(why, "event_severity out of range");
  }
  if (!std::isfinite(in.mission_time_s())) return Fail(why, "mission_time_s is not finite");
  if (in.code().size() == 0) return Fail(why, "code is empty");
  const std::string code = in.code().to_string();
  const std::string text = in.text().to_string();
  if (TextProblem(code, kEventCodeBound, "code", why)) return false;
  if (!IsCode(code)) return Fail(why, "code holds a character other than a-z, 0-9 and _");
  if (TextProblem(text, kEventTextBound, "text", why)) return false;
  const auto& p = in.pos_enu_m();
  const bool nowhere = std::isnan(p[0]) && std::isnan(p[1]) && std::isnan(p[2]);
  if (!nowhere && !(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) {
    return Fail(why, "pos_enu_m is neither finite nor all NaN");
  }
  out->source_id = in.source_id();
  out->seq = in.seq();
  out->mission_time_s = in.mission_time_s();
  out->severity = static_cast<types::Severity>(in.event_severity());
  out->code = code;
  out->text = text;
  out->p_W = Eigen::Vector3d(p[0], p[1], p[2]);
  return true;
}

}  // namespace swarm::comms
