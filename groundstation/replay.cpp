// Run logs read back: see replay.hpp.
#include "replay.hpp"

#include "swarm/app/json.hpp"

namespace swarm::gs {

using nlohmann::json;

bool RunLogReader::Open(const std::string& path, std::string* error) {
  in_.open(path);
  if (!in_) {
    *error = path + ": cannot open the run log";
    return false;
  }
  return true;
}

bool RunLogReader::Next(json* record) {
  std::string line;
  while (std::getline(in_, line)) {
    ++lines_;
    json rec = json::parse(line, nullptr, false);
    if (rec.is_discarded() || !rec.is_object() || !rec.contains("t_s") || !rec["t_s"].is_number()) {
      ++unreadable_;  // a torn last line, or not ours
      continue;
    }
    *record = std::move(rec);
    return true;
  }
  return false;
}

namespace {

template <typename T>
bool Feed(const json& sample, double now, ConsoleModel* model, const std::string& topic) {
  T v;
  if (!app::FromJson(sample, &v)) {
    model->OnRejected(topic, "unreadable in the run log", now);
    return false;
  }
  if constexpr (std::is_same_v<T, types::AgentState>) model->OnState(v, now);
  if constexpr (std::is_same_v<T, types::CoverageState>) model->OnCoverage(v, now);
  if constexpr (std::is_same_v<T, types::Detection>) model->OnDetection(v, now);
  if constexpr (std::is_same_v<T, types::RescueTask>) model->OnRescue(v, now);
  if constexpr (std::is_same_v<T, types::Event>) model->OnEvent(v, now);
  if constexpr (std::is_same_v<T, types::CommandAck>) model->OnCommandAck(v, now);
  return true;
}

}  // namespace

bool FeedRecord(const json& rec, ConsoleModel* model) {
  const double now = rec["t_s"].get<double>();
  const std::string kind = rec.value("kind", ""), topic = rec.value("topic", "");
  model->Tick(now);
  if (kind == "rejected") {
    model->OnRejected(topic, rec.value("why", std::string("rejected")), now);
    return true;
  }
  if (kind == "writer_lost") {
    if (!rec.contains("agent_id") || !rec["agent_id"].is_number_unsigned()) return false;
    model->OnTransportLost(rec["agent_id"].get<types::AgentId>(), now);
    return true;
  }
  if (kind == "command") {
    const auto id = rec.find("command_id");
    const auto targets = rec.find("targets");
    if (id == rec.end() || !id->is_number_unsigned() || targets == rec.end() ||
        !targets->is_array()) {
      return false;
    }
    std::vector<types::AgentId> ts;
    for (const auto& t : *targets) {
      if (t.is_number_unsigned()) ts.push_back(t.get<types::AgentId>());
    }
    model->CommandSent(id->get<std::uint64_t>(), rec.value("label", std::string("?")), ts, now);
    return true;
  }
  if (kind != "sample" || !rec.contains("sample")) return false;
  const json& s = rec["sample"];
  if (topic == "swarm/state") return Feed<types::AgentState>(s, now, model, topic);
  if (topic == "swarm/coverage") return Feed<types::CoverageState>(s, now, model, topic);
  if (topic == "swarm/detection") return Feed<types::Detection>(s, now, model, topic);
  if (topic == "swarm/rescue") return Feed<types::RescueTask>(s, now, model, topic);
  if (topic == "swarm/event") return Feed<types::Event>(s, now, model, topic);
  if (topic == "swarm/command_ack") return Feed<types::CommandAck>(s, now, model, topic);
  return false;  // election, allocation, acks: recorded for the record, not shown
}

}  // namespace swarm::gs
