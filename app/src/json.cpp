// JSON forms of the core types.
#include "swarm/app/json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace swarm::app {
using nlohmann::json;

json Number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string DigestHex(std::uint64_t d) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(d));
  return buf;
}

namespace {
json Vec(const Eigen::Vector3d& v) { return {Number(v.x()), Number(v.y()), Number(v.z())}; }
json Vec(const Eigen::Vector2d& v) { return {Number(v.x()), Number(v.y())}; }
json RegionJson(const types::Region& r) {
  json out = json::array();
  for (const auto& v : r.vertices_W) out.push_back(Vec(v));
  return out;
}
}  // namespace

json ToJson(const ledger::Verdict& v) {
  json reasons = json::array();
  for (const auto& r : v.reasons) reasons.push_back({{"code", r.code}, {"text", r.text}});
  return {{"outcome", ledger::ToString(v.outcome)}, {"reasons", reasons}};
}

json ToJson(const types::AgentState& v) {
  return {{"agent_id", v.agent_id},
          {"incarnation", v.incarnation},
          {"seq", v.seq},
          {"mission_time_s", Number(v.mission_time_s)},
          {"role", types::ToString(v.role)},
          {"mode", types::ToString(v.mode)},
          {"pos_enu_m", Vec(v.p_W)},
          {"vel_enu_m_s", Vec(v.v_W)},
          {"att_q_wb", {v.q_WB.w(), v.q_WB.x(), v.q_WB.y(), v.q_WB.z()}},
          {"battery_soc", Number(v.battery_soc)},
          {"battery_voltage_v", Number(v.battery_voltage_v)},
          {"health", Number(v.health)},
          {"term", v.term},
          {"leader_id", v.leader_id},
          {"allocation_version", v.allocation_version},
          {"unacked_reports", v.unacked_reports},
          {"scenario_digest", DigestHex(v.scenario_digest)},
          {"onward_vel_enu_m_s", Vec(v.onward_v_W)}};
}

json ToJson(const types::ElectionMessage& v) {
  return {{"sender_id", v.sender_id},
          {"kind", types::ToString(v.kind)},
          {"term", v.term},
          {"candidate_id", v.candidate_id},
          {"granted", v.granted},
          {"score", Number(v.score)},
          {"mission_time_s", Number(v.mission_time_s)}};
}

json ToJson(const types::Allocation& v) {
  json assignments = json::array();
  for (const auto& a : v.assignments) {
    json regions = json::array();
    for (const auto& r : a.regions) regions.push_back(RegionJson(r));
    assignments.push_back({{"agent_id", a.agent_id},
                           {"pattern", types::ToString(a.pattern)},
                           {"regions_enu_m", regions}});
  }
  return {{"issuer_id", v.issuer_id},
          {"term", v.term},
          {"version", v.version},
          {"mission_time_s", Number(v.mission_time_s)},
          {"assignments", assignments}};
}

json ToJson(const types::CoverageState& v) {
  std::size_t swept = 0;
  for (std::uint8_t b : v.swept_bits) swept += static_cast<std::size_t>(__builtin_popcount(b));
  return {{"agent_id", v.agent_id},
          {"seq", v.seq},
          {"mission_time_s", Number(v.mission_time_s)},
          {"origin_enu_m", Vec(v.origin_W)},
          {"cell_size_m", Number(v.cell_size_m)},
          {"cols", v.cols},
          {"rows", v.rows},
          {"first_byte", v.first_byte},
          {"swept_cell_count", swept},
          // The bitset as base64 (a list of cells would be ten times larger).
          {"swept_bits_b64", Base64(v.swept_bits)}};
}

json ToJson(const types::Detection& v) {
  return {{"detection_id", v.detection_id},
          {"reporter_id", v.reporter_id},
          {"relay_id", v.relay_id},
          {"mission_time_s", Number(v.mission_time_s)},
          {"pos_enu_m", Vec(v.p_W)},
          {"confidence", Number(v.confidence)},
          {"looks", v.looks}};
}

json ToJson(const types::DetectionAck& v) {
  return {{"detection_id", v.detection_id},
          {"acker_id", v.acker_id},
          {"mission_time_s", Number(v.mission_time_s)}};
}

json ToJson(const types::RescueTask& v) {
  return {{"task_id", v.task_id},
          {"issuer_id", v.issuer_id},
          {"rescuer_id", v.rescuer_id},
          {"term", v.term},
          {"revision", v.revision},
          {"status", types::ToString(v.status)},
          {"mission_time_s", Number(v.mission_time_s)},
          {"center_enu_m", Vec(v.center_W)},
          {"radius_m", Number(v.radius_m)},
          {"flight_level_m", Number(v.flight_level_m)},
          {"detection_ids", v.detection_ids}};
}

json ToJson(const types::MissionCommand& v) {
  return {{"target_id", v.target_id},           {"command_id", v.command_id},
          {"kind", types::ToString(v.kind)},    {"epoch_unix_ns", v.epoch_unix_ns},
          {"time_scale", Number(v.time_scale)}, {"region_enu_m", RegionJson(v.region)}};
}

json ToJson(const types::CommandAck& v) {
  return {{"agent_id", v.agent_id},
          {"command_id", v.command_id},
          {"accepted", v.accepted},
          {"reason", v.reason},
          {"mission_time_s", Number(v.mission_time_s)}};
}

json ToJson(const types::FaultCommand& v) {
  return {{"target_id", v.target_id},          {"fault_id", v.fault_id},
          {"kind", types::ToString(v.kind)},   {"index", v.index},
          {"magnitude", Number(v.magnitude)},  {"start_mission_s", Number(v.start_mission_s)},
          {"duration_s", Number(v.duration_s)}};
}

json ToJson(const types::Event& v) {
  return {{"source_id", v.source_id},
          {"seq", v.seq},
          {"mission_time_s", Number(v.mission_time_s)},
          {"severity", types::ToString(v.severity)},
          {"code", v.code},
          {"text", v.text},
          {"pos_enu_m", Vec(v.p_W)}};
}

namespace {
constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
}  // namespace

std::string Base64(const std::vector<std::uint8_t>& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = bytes[i];
    const std::uint32_t b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0u;
    const std::uint32_t b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0u;
    const std::uint32_t n = (b0 << 16) | (b1 << 8) | b2;
    out += kBase64[(n >> 18) & 63u];
    out += kBase64[(n >> 12) & 63u];
    out += i + 1 < bytes.size() ? kBase64[(n >> 6) & 63u] : '=';
    out += i + 2 < bytes.size() ? kBase64[n & 63u] : '=';
  }
  return out;
}

bool FromBase64(const std::string& text, std::vector<std::uint8_t>* out) {
  if (text.size() % 4 != 0) return false;
  std::vector<std::uint8_t> bytes;
  bytes.reserve(text.size() / 4 * 3);
  for (size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t n = 0;
    int pad = 0;
    for (size_t k = 0; k < 4; ++k) {
      const char c = text[i + k];
      std::uint32_t v = 0;
      if (c == '=') {
        // Padding only at the end, at most two.
        if (i + 4 != text.size() || k < 2) return false;
        ++pad;
      } else {
        if (pad > 0) return false;
        const char* at = std::char_traits<char>::find(kBase64, 64, c);
        if (at == nullptr) return false;
        v = static_cast<std::uint32_t>(at - kBase64);
      }
      n = (n << 6) | v;
    }
    bytes.push_back(static_cast<std::uint8_t>((n >> 16) & 255u));
    if (pad < 2) bytes.push_back(static_cast<std::uint8_t>((n >> 8) & 255u));
    if (pad < 1) bytes.push_back(static_cast<std::uint8_t>(n & 255u));
  }
  *out = std::move(bytes);
  return true;
}

namespace {

// An enum from the name ToString gives it.
template <typename E>
bool EnumFrom(const json& j, int count, E* out) {
  if (!j.is_string()) return false;
  for (int k = 0; k < count; ++k) {
    if (j.get<std::string>() == types::ToString(static_cast<E>(k))) {
      *out = static_cast<E>(k);
      return true;
    }
  }
  return false;
}

template <typename T>
bool Num(const json& j, const char* key, T* out) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return false;
  *out = it->get<T>();
  return true;
}

bool Vec3(const json& j, const char* key, Eigen::Vector3d* out) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_array() || it->size() != 3) return false;
  for (int k = 0; k < 3; ++k) {
    if (!(*it)[static_cast<size_t>(k)].is_number()) return false;
    (*out)[k] = (*it)[static_cast<size_t>(k)].get<double>();
  }
  return true;
}

}  // namespace

bool FromJson(const json& j, types::AgentState* out) {
  if (!j.is_object()) return false;
  types::AgentState s;
  if (!Num(j, "agent_id", &s.agent_id) || !Num(j, "incarnation", &s.incarnation) ||
      !Num(j, "seq", &s.seq) || !Num(j, "mission_time_s", &s.mission_time_s) ||
      !Vec3(j, "pos_enu_m", &s.p_W) || !EnumFrom(j.value("role", json()), 2, &s.role) ||
      !EnumFrom(j.value("mode", json()), 11, &s.mode)) {
    return false;
  }
  Vec3(j, "vel_enu_m_s", &s.v_W);
  Vec3(j, "onward_vel_enu_m_s", &s.onward_v_W);  // absent in older logs: zero
  if (const auto q = j.find("att_q_wb"); q != j.end() && q->is_array() && q->size() == 4) {
    double wxyz[4];
    bool numbers = true;
    for (std::size_t k = 0; k < 4; ++k) {
      numbers = numbers && (*q)[k].is_number();
      if (numbers) wxyz[k] = (*q)[k].get<double>();
    }
    if (numbers) s.q_WB = Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  }
  Num(j, "battery_soc", &s.battery_soc);  // null when unknown
  Num(j, "battery_voltage_v", &s.battery_voltage_v);
  Num(j, "health", &s.health);
  Num(j, "term", &s.term);
  Num(j, "leader_id", &s.leader_id);
  Num(j, "allocation_version", &s.allocation_version);
  Num(j, "unacked_reports", &s.unacked_reports);  // absent in older logs: 0
  if (j.contains("scenario_digest") && j["scenario_digest"].is_string()) {  // absent: 0
    s.scenario_digest = std::strtoull(j["scenario_digest"].get<std::string>().c_str(), nullptr, 16);
  }
  *out = s;
  return true;
}

bool FromJson(const json& j, types::CoverageState* out) {
  if (!j.is_object()) return false;
  types::CoverageState c;
  if (!Num(j, "agent_id", &c.agent_id) || !Num(j, "seq", &c.seq) ||
      !Num(j, "mission_time_s", &c.mission_time_s) || !Num(j, "cols", &c.cols) ||
      !Num(j, "rows", &c.rows) || !j.contains("swept_bits_b64") ||
      !j["swept_bits_b64"].is_string() ||
      !FromBase64(j["swept_bits_b64"].get<std::string>(), &c.swept_bits)) {
    return false;
  }
  Num(j, "first_byte", &c.first_byte);    // absent in older logs: a snapshot
  Num(j, "cell_size_m", &c.cell_size_m);  // absent in older logs
  if (const auto o = j.find("origin_enu_m"); o != j.end() && o->is_array() && o->size() == 2 &&
                                             (*o)[0].is_number() && (*o)[1].is_number()) {
    c.origin_W = {(*o)[0].get<double>(), (*o)[1].get<double>()};
  }
  *out = c;
  return true;
}

bool FromJson(const json& j, types::Detection* out) {
  if (!j.is_object()) return false;
  types::Detection d;
  if (!Num(j, "detection_id", &d.detection_id) || !Num(j, "reporter_id", &d.reporter_id) ||
      !Num(j, "relay_id", &d.relay_id) || !Num(j, "mission_time_s", &d.mission_time_s) ||
      !Vec3(j, "pos_enu_m", &d.p_W)) {
    return false;
  }
  Num(j, "confidence", &d.confidence);
  Num(j, "looks", &d.looks);
  *out = d;
  return true;
}

bool FromJson(const json& j, types::RescueTask* out) {
  if (!j.is_object()) return false;
  types::RescueTask r;
  const auto c = j.find("center_enu_m");
  if (!Num(j, "task_id", &r.task_id) || !Num(j, "issuer_id", &r.issuer_id) ||
      !Num(j, "rescuer_id", &r.rescuer_id) || !Num(j, "term", &r.term) ||
      !Num(j, "mission_time_s", &r.mission_time_s) ||
      !EnumFrom(j.value("status", json()), 5, &r.status) || c == j.end() || !c->is_array() ||
      c->size() != 2 || !(*c)[0].is_number() || !(*c)[1].is_number()) {
    return false;
  }
  r.center_W = {(*c)[0].get<double>(), (*c)[1].get<double>()};
  Num(j, "revision", &r.revision);  // absent in logs recorded before revisions
  Num(j, "radius_m", &r.radius_m);
  Num(j, "flight_level_m", &r.flight_level_m);
  const auto ids = j.find("detection_ids");
  if (ids != j.end() && ids->is_array()) {
    for (const auto& id : *ids) {
      if (id.is_number_unsigned()) r.detection_ids.push_back(id.get<std::uint64_t>());
    }
  }
  *out = r;
  return true;
}

bool FromJson(const json& j, types::Event* out) {
  if (!j.is_object()) return false;
  types::Event e;
  if (!Num(j, "source_id", &e.source_id) || !Num(j, "seq", &e.seq) ||
      !Num(j, "mission_time_s", &e.mission_time_s) ||
      !EnumFrom(j.value("severity", json()), 3, &e.severity) || !j.contains("code") ||
      !j["code"].is_string() || j["code"].get<std::string>().empty()) {
    return false;
  }
  e.code = j["code"].get<std::string>();
  if (j.contains("text") && j["text"].is_string()) e.text = j["text"].get<std::string>();
  Vec3(j, "pos_enu_m", &e.p_W);  // null (nowhere) stays NaN
  *out = e;
  return true;
}

bool FromJson(const json& j, types::CommandAck* out) {
  if (!j.is_object()) return false;
  types::CommandAck a;
  const auto acc = j.find("accepted");
  if (!Num(j, "agent_id", &a.agent_id) || !Num(j, "command_id", &a.command_id) || acc == j.end() ||
      !acc->is_boolean()) {
    return false;
  }
  a.accepted = acc->get<bool>();
  if (j.contains("reason") && j["reason"].is_string()) a.reason = j["reason"].get<std::string>();
  Num(j, "mission_time_s", &a.mission_time_s);
  *out = a;
  return true;
}

}  // namespace swarm::app
