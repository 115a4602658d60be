// The invariants of one real-process run and its recovery figures: see live_judge.hpp.
#include "live_judge.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>

namespace swarm::faults {

namespace {

using nlohmann::json;
using types::AgentId;

// What the run log says, for the invariants.
struct LogView {
  struct State {
    double unix_s;
    types::AgentState s;
  };
  std::vector<State> states;
  std::vector<std::pair<double, json>> members;      // unix s, record
  std::vector<std::pair<double, json>> allocations;  // unix s, sample
};

LogView ReadLog(const std::string& path) {
  LogView v;
  std::ifstream in(path);
  std::string line;
  double base = 0.0;  // unix seconds at the current ground station's t_s = 0
  while (std::getline(in, line)) {
    const json r = json::parse(line, nullptr, false);
    if (r.is_discarded() || !r.is_object() || !r.contains("t_s")) continue;
    const std::string kind = r.value("kind", "");
    if (kind == "start") {  // a ground station (re)started: its clock starts again
      base = static_cast<double>(r.value("unix_ns", std::int64_t{0})) * 1e-9;
      continue;
    }
    const double t = base + r["t_s"].get<double>();
    if (kind == "member") {
      v.members.emplace_back(t, r);
    } else if (kind == "sample" && r.value("topic", "") == "swarm/state") {
      const json& s = r["sample"];
      types::AgentState st;
      st.agent_id = s.value("agent_id", AgentId{0});
      st.term = s.value("term", 0u);
      st.leader_id = s.value("leader_id", AgentId{0});
      const auto mode = s.value("mode", std::string());
      for (int k = 0; k <= static_cast<int>(types::Mode::kHold); ++k) {
        if (mode == types::ToString(static_cast<types::Mode>(k))) {
          st.mode = static_cast<types::Mode>(k);
        }
      }
      if (s.contains("pos_enu_m") && s["pos_enu_m"].is_array() && s["pos_enu_m"].size() == 3 &&
          s["pos_enu_m"][0].is_number()) {
        st.p_W = {s["pos_enu_m"][0].get<double>(), s["pos_enu_m"][1].get<double>(),
                  s["pos_enu_m"][2].get<double>()};
      }
      v.states.push_back({t, st});
    } else if (kind == "sample" && r.value("topic", "") == "swarm/allocation") {
      v.allocations.emplace_back(t, r["sample"]);
    }
  }
  return v;
}

// One violation of each invariant per run: the first says the most.
class Violations {
 public:
  void Add(campaign::Invariant inv, const std::string& detail) {
    for (const auto& v : list_) {
      if (v.invariant == inv) return;
    }
    list_.push_back({inv, detail, 0.0});
  }
  std::vector<campaign::Violation> Take() { return std::move(list_); }

 private:
  std::vector<campaign::Violation> list_;
};

// One leader per term: no two agents name different leaders for the same term.
void CheckOneLeaderPerTerm(const LogView& log, Violations* v) {
  std::map<std::uint32_t, std::set<AgentId>> leaders;
  for (const auto& st : log.states) {
    if (st.s.leader_id != types::kNoAgent) leaders[st.s.term].insert(st.s.leader_id);
  }
  for (const auto& [term, ls] : leaders) {
    if (ls.size() > 1) {
      std::string who;
      for (AgentId l : ls) who += (who.empty() ? "" : ", ") + std::to_string(l);
      v->Add(campaign::Invariant::kOneLeaderPerTerm,
             "term " + std::to_string(term) + ": leaders " + who);
    }
  }
}

// A leader within the bound: while the agents within reach (alive, and not frozen, muted or
// cut off) are more than half the electorate (every agent but those that announced their
// failure), most of them follow one of their own, again within leader_within_s (protocol
// seconds: wall seconds here). Judged from the states the ground station logged, so not while
// it was down, nor in the second after it came back.
void CheckLeaderBound(const LogView& log,
                      const mission::Scenario& scenario,
                      const campaign::Campaign& campaign,
                      const LiveRecord& record,
                      Violations* v,
                      LiveFigures* figures) {
  std::vector<campaign::ObservedState> seen;
  for (const auto& st : log.states) {
    seen.push_back({st.unix_s, st.s.agent_id, st.s.leader_id, st.s.mode == types::Mode::kFailed});
  }
  std::vector<AgentId> ids;
  for (const auto& a : scenario.agents) ids.push_back(a.id);
  const double worst =
      campaign::LongestLeaderlessSpell(seen, ids, record.absent, record.gs_outages);
  const double bound = campaign.bounds.leader_within_s;
  if (worst > bound) {
    char detail[160];
    std::snprintf(detail, sizeof(detail),
                  "agents within reach, a quorum, without a leader for %.2f s (bound %.2f s)",
                  worst, bound);
    v->Add(campaign::Invariant::kLeaderWithinBound, detail);
  }
  figures->leaderless.push_back(worst);
}

// No collision: airborne agents apart (states close in time), and nobody unharmed failed.
void CheckCollisions(const LogView& log,
                     const campaign::Campaign& campaign,
                     const LiveRecord& record,
                     Violations* v) {
  double min_sep = 1e9;
  for (std::size_t i = 0; i < log.states.size(); ++i) {
    const auto& a = log.states[i];
    if (a.s.p_W.z() < 2.0) continue;
    for (std::size_t j = i + 1; j < log.states.size() && log.states[j].unix_s - a.unix_s < 0.05;
         ++j) {
      const auto& b = log.states[j];
      if (b.s.agent_id == a.s.agent_id || b.s.p_W.z() < 2.0) continue;
      min_sep = std::min(min_sep, (a.s.p_W - b.s.p_W).norm());
    }
    if (a.s.mode == types::Mode::kFailed && !record.hurt.count(a.s.agent_id)) {
      v->Add(campaign::Invariant::kNoCollision,
             "agent " + std::to_string(a.s.agent_id) + " failed unharmed");
    }
  }
  if (min_sep < campaign.bounds.min_separation_m) {
    v->Add(campaign::Invariant::kNoCollision,
           "two airborne agents within " + std::to_string(min_sep) + " m");
  }
}

// The mission completes while an able searcher survives, with every survivor and the whole
// area. True when the ground station ended on its --until.
bool CheckCompletion(const json& summary,
                     const mission::Scenario& scenario,
                     const LiveRecord& record,
                     Violations* v) {
  const bool complete = summary.is_object() && summary.value("reason", "") == "until";
  bool able = false;
  for (const auto& a : scenario.agents) {
    if (a.role == types::Role::kSearch && !record.hurt.count(a.id)) able = true;
  }
  if (able && !complete) {
    v->Add(campaign::Invariant::kMissionCompletes,
           "the ground station ended with '" +
               (summary.is_object() ? summary.value("reason", std::string("?"))
                                    : std::string("no summary")) +
               "' with an able searcher alive");
  }
  if (complete) {
    const json& m = summary["mission"];
    if (m.value("survivors_found", -1) != static_cast<int>(scenario.survivors.size())) {
      v->Add(campaign::Invariant::kDetectionDelivered,
             "survivors found " + m["survivors_found"].dump() + " of " +
                 std::to_string(scenario.survivors.size()));
    }
    if (m.value("coverage", 0.0) < 1.0)
      v->Add(campaign::Invariant::kCellsHeld, "coverage below 1 at the end");
  }
  return complete;
}

bool Silent(const Injected& in) {
  return in.fault.action == campaign::FaultAction::kKill ||
         in.fault.action == campaign::FaultAction::kFreeze;
}

// Recovery at the ground station, wall seconds, of one applied fault: its victim logged lost
// (a silent fault), a new leader of a later term (a leader's), and an allocation without it.
void Recovery(const LogView& log, const Injected& in, LiveFigures* figures) {
  const bool silent = Silent(in);
  if (silent) {
    for (const auto& [t, r] : log.members) {
      if (t >= in.unix_s && r.value("agent_id", 0) == in.target && r.value("event", "") == "lost") {
        figures->detect.push_back(t - in.unix_s);
        break;
      }
    }
  }
  const bool lost = silent || in.fault.action == campaign::FaultAction::kCrash;
  if (in.was_leader && lost) {
    for (const auto& st : log.states) {
      if (st.unix_s >= in.unix_s && st.s.term > in.term && st.s.leader_id != types::kNoAgent &&
          st.s.leader_id != in.target) {
        figures->elect.push_back(st.unix_s - in.unix_s);
        break;
      }
    }
  }
  if (!lost) return;
  for (const auto& [t, a] : log.allocations) {
    if (t < in.unix_s || !a.contains("assignments")) continue;
    bool without = true;
    for (const auto& as : a["assignments"])
      without = without && as.value("agent_id", 0) != in.target;
    if (without) {
      figures->realloc.push_back(t - in.unix_s);
      break;
    }
  }
}

}  // namespace

LiveJudgement JudgeLiveRun(const std::string& dir,
                           const mission::Scenario& scenario,
                           const campaign::Campaign& campaign,
                           const LiveRecord& record,
                           LiveFigures* figures) {
  const LogView log = ReadLog(dir + "/gs_log.jsonl");
  const json summary = json::parse(std::ifstream(dir + "/summary.json"), nullptr, false);
  Violations v;
  CheckOneLeaderPerTerm(log, &v);
  CheckLeaderBound(log, scenario, campaign, record, &v, figures);
  CheckCollisions(log, campaign, record, &v);
  LiveJudgement j;
  j.complete = CheckCompletion(summary, scenario, record, &v);
  for (const auto& in : record.injected) {
    j.faults.push_back({{"action", campaign::ToString(in.fault.action)},
                        {"at_s", in.fault.at_s},
                        {"target", in.target},
                        {"applied", in.applied},
                        {"what", in.what}});
    if (in.applied && in.target != types::kNoAgent) Recovery(log, in, figures);
  }
  j.violations = v.Take();
  return j;
}

}  // namespace swarm::faults
