#include "campaign_file.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "swarm/app/process.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/mission/yaml_checker.hpp"

namespace swarm::faults {

namespace {

using campaign::FaultAction;

// The campaign file's reader: the shared checker (file:line: field: reason (got value)), and
// what only campaign files have (ranges, actions).
class Reader : public mission::YamlChecker {
 public:
  explicit Reader(std::string path) : YamlChecker(std::move(path)) {}
  using YamlChecker::Integer;

  void Problem(const YAML::Node& at, const std::string& field, const std::string& why) {
    ProblemShowing(at, field, why);
  }
  bool Integer(const YAML::Node& map,
               const std::string& key,
               const std::string& path,
               int lo,
               int hi,
               int* out) {
    long long v = 0;
    if (!Integer(map, key, path, lo, hi, &v)) return false;
    *out = static_cast<int>(v);
    return true;
  }
  // [lo, hi] or one number (both ends).
  void Range(const YAML::Node& map,
             const std::string& key,
             const std::string& path,
             double lo,
             double hi,
             double* a,
             double* b) {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) return;
    const std::string field = path.empty() ? key : path + "." + key;
    if (n.IsScalar()) {
      double v = 0.0;
      if (Number(map, key, path, lo, hi, &v)) *a = *b = v;
      return;
    }
    if (!n.IsSequence() || n.size() != 2) {
      Problem(n, field, "must be a number or a [min, max] pair");
      return;
    }
    try {
      const double x = n[0].as<double>(), y = n[1].as<double>();
      if (!(x >= lo && y <= hi && x <= y)) {
        Problem(n, field, "must be [min, max] with " + Fmt(lo) + " <= min <= max <= " + Fmt(hi));
        return;
      }
      *a = x;
      *b = y;
    } catch (const YAML::Exception&) {
      Problem(n, field, "must be a [min, max] pair of numbers");
    }
  }
  // A section that must be a mapping: false (and a problem) if it is something else.
  bool Mapping(const YAML::Node& n, const std::string& field) {
    if (n.IsMap()) return true;
    Problem(n, field, "must be a mapping of keys to values");
    return false;
  }
  std::optional<FaultAction> Action(const YAML::Node& n, const std::string& field) {
    const auto a =
        n.IsDefined() && n.IsScalar() ? campaign::FaultActionFromString(n.Scalar()) : std::nullopt;
    if (!a) Problem(n, field, "must be one of: " + Actions());
    return a;
  }
  static std::string Actions() {
    std::string s;
    for (int k = 0; k < campaign::kFaultActions; ++k) {
      s += (s.empty() ? "" : ", ") + std::string(campaign::ToString(static_cast<FaultAction>(k)));
    }
    return s;
  }
  static std::string Fmt(double v) {
    std::ostringstream os;
    os << std::setprecision(15) << v;  // 10000000, not 1e+07
    return os.str();
  }
};

// The timed faults: a list of mappings, each checked field by field.
void CheckFaults(const YAML::Node& list, Reader* r, campaign::Campaign* c) {
  if (!list.IsSequence()) r->Problem(list, "faults", "must be a list of faults");
  for (std::size_t k = 0; list.IsSequence() && k < list.size(); ++k) {
    const YAML::Node f = list[k];
    const std::string at = "faults[" + std::to_string(k) + "]";
    if (!r->Mapping(f, at)) continue;
    r->Keys(f, at, {"action", "target", "id", "at_s", "duration_s", "magnitude", "index"});
    campaign::PlannedFault p;
    if (!f["action"].IsDefined()) {
      r->Problem(f, at + ".action", "required: one of " + Reader::Actions());
    } else if (const auto a = r->Action(f["action"], at + ".action")) {
      p.action = *a;
    }
    if (f["target"].IsDefined()) {
      const auto t = f["target"].IsScalar() ? campaign::TargetRuleFromString(f["target"].Scalar())
                                            : std::nullopt;
      if (!t) {
        r->Problem(f["target"], at + ".target",
                   "must be one of: id, leader, follower, random, searcher, rescuer");
      } else {
        p.target = *t;
      }
    }
    int id = 0;
    if (r->Integer(f, "id", at, 1, 65535, &id)) p.id = static_cast<types::AgentId>(id);
    if (p.target == campaign::TargetRule::kId && p.id == types::kNoAgent) {
      r->Problem(f, at + ".id", "required with target: id");
    }
    if (!r->Number(f, "at_s", at, 0.0, 1e6, &p.at_s)) {
      if (!f["at_s"].IsDefined()) r->Problem(f, at + ".at_s", "required: mission time, s");
    }
    r->Number(f, "duration_s", at, 0.0, 1e6, &p.duration_s);
    r->Number(f, "magnitude", at, 0.0, 1000.0, &p.magnitude);
    r->Integer(f, "index", at, 0, 3, &p.index);
    c->timed.push_back(p);
  }
}

// The random faults: how many, when, how long, of which actions.
void CheckRandom(const YAML::Node& n, Reader* r, campaign::Campaign* c) {
  r->Keys(n, "random", {"count", "between_s", "duration_s", "actions"});
  double lo = 0, hi = 0;
  r->Range(n, "count", "random", 0.0, 100.0, &lo, &hi);
  c->random.count_min = static_cast<int>(lo);
  c->random.count_max = static_cast<int>(hi);
  r->Range(n, "between_s", "random", 0.0, 1e6, &c->random.from_s, &c->random.to_s);
  r->Range(n, "duration_s", "random", 0.0, 1e6, &c->random.duration_min_s,
           &c->random.duration_max_s);
  const YAML::Node acts = n["actions"];
  if (!acts.IsDefined() || !acts.IsSequence() || acts.size() == 0) {
    r->Problem(acts.IsDefined() ? acts : n, "random.actions",
               "required: a list of actions (" + Reader::Actions() + ")");
  } else {
    for (std::size_t k = 0; k < acts.size(); ++k) {
      if (const auto a = r->Action(acts[k], "random.actions[" + std::to_string(k) + "]")) {
        c->random.actions.push_back(*a);
      }
    }
  }
}

CampaignFile CheckCampaign(const YAML::Node& root, const std::string& path) {
  namespace fs = std::filesystem;
  CampaignFile out;
  out.path = path;
  Reader r(path);
  if (!root.IsMap()) {
    throw mission::ScenarioError({path + ":1: the campaign file must be a mapping"});
  }
  r.Keys(root, "",
         {"name", "description", "scenario", "seeds", "runs", "time_scale", "max_mission_s",
          "network", "bounds", "faults", "random"});
  campaign::Campaign& c = out.campaign;
  if (root["name"].IsDefined()) c.name = root["name"].Scalar();
  if (!root["scenario"].IsDefined() || !root["scenario"].IsScalar() ||
      root["scenario"].Scalar().empty()) {
    r.Problem(root["scenario"].IsDefined() ? root["scenario"] : root, "scenario",
              "required: the scenario file, relative to this file");
  } else {
    const fs::path s(root["scenario"].Scalar());
    out.scenario_path = s.is_absolute() ? s.string() : (fs::path(path).parent_path() / s).string();
  }
  r.Integer(root, "seeds", "", 1, 10000000, &out.seeds);
  r.Integer(root, "runs", "", 1, 100000, &out.runs);
  r.Number(root, "max_mission_s", "", 1.0, 1e6, &c.max_mission_s);
  r.Number(root, "time_scale", "", types::kMinTimeScale, types::kMaxTimeScale, &out.time_scale);
  if (const YAML::Node n = root["network"]; n.IsDefined() && r.Mapping(n, "network")) {
    r.Keys(n, "network", {"loss", "duplicate", "latency_ms"});
    r.Range(n, "loss", "network", 0.0, 0.9, &c.network.loss_min, &c.network.loss_max);
    r.Range(n, "duplicate", "network", 0.0, 0.9, &c.network.duplicate_min,
            &c.network.duplicate_max);
    double lo = c.network.latency_min_s * 1e3, hi = c.network.latency_max_s * 1e3;
    r.Range(n, "latency_ms", "network", 0.0, 5000.0, &lo, &hi);
    c.network.latency_min_s = lo * 1e-3;
    c.network.latency_max_s = hi * 1e-3;
  }
  if (const YAML::Node n = root["bounds"]; n.IsDefined() && r.Mapping(n, "bounds")) {
    r.Keys(n, "bounds", {"leader_within_s", "min_separation_m"});
    r.Number(n, "leader_within_s", "bounds", 0.01, 3600.0, &c.bounds.leader_within_s);
    r.Number(n, "min_separation_m", "bounds", 0.0, 100.0, &c.bounds.min_separation_m);
  }
  if (const YAML::Node list = root["faults"]; list.IsDefined()) CheckFaults(list, &r, &c);
  if (const YAML::Node n = root["random"]; n.IsDefined() && r.Mapping(n, "random")) {
    CheckRandom(n, &r, &c);
  }
  if (!r.problems().empty()) throw mission::ScenarioError(r.problems());
  return out;
}

}  // namespace

CampaignFile LoadCampaignFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw mission::ScenarioError({path + ": cannot open the campaign file"});
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ParseCampaignFile(text, path);
}

CampaignFile ParseCampaignFile(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw mission::ScenarioError(
        {path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg});
  }
  // Every shape is checked before it is read; should one slip through, it is still a problem
  // with the file and line, not an exception out of the harness.
  try {
    return CheckCampaign(root, path);
  } catch (const YAML::Exception& e) {
    throw mission::ScenarioError(
        {path + ":" + std::to_string(e.mark.line + 1) + ": malformed campaign file: " + e.msg});
  }
}

bool LoadCampaignAndScenario(const std::string& campaign_path,
                             const std::string& scenario_override,
                             CampaignFile* file,
                             mission::Scenario* scenario,
                             std::string* scenario_path) {
  try {
    *file = LoadCampaignFile(campaign_path);
  } catch (const mission::ScenarioError& e) {
    for (const auto& p : e.problems()) std::cerr << p << "\n";
    std::cerr << campaign_path << ": " << e.problems().size() << " problem(s); campaign rejected\n";
    return false;
  }
  *scenario_path = scenario_override.empty() ? file->scenario_path : scenario_override;
  if (!app::LoadScenarioOrReport(*scenario_path, scenario)) return false;
  if (file->time_scale > 0.0) scenario->time_scale = file->time_scale;
  return true;
}

}  // namespace swarm::faults
