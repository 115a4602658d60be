// swarm_sim: the deterministic mission simulation from the command line. Every agent of a
// scenario and a ground station in one process, in lockstep, over a simulated network; one
// seed, one run, exactly reproducible. Faults: --crash ID@T (a silent kill, mission seconds),
// --fail ID@T (a failure the agent announces), network loss and duplication. Prints progress
// and a JSON result.
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "swarm/app/json.hpp"
#include "swarm/app/process.hpp"
#include "swarm/coordination/allocation.hpp"
#include "swarm/sim/mission_sim.hpp"

namespace {

// Claims of coverage the agents' brains dropped as out of every camera's reach: 0 in an honest
// swarm (a late joiner's are confirmed, not dropped, once a second agent claims them).
std::uint64_t AgentsImplausibleClaims(const swarm::sim::MissionSim& sim) {
  std::uint64_t n = 0;
  for (const auto id : sim.ids()) n += sim.agent(id).brain().implausible_coverage_claims();
  return n;
}

namespace app = swarm::app;
namespace brain = swarm::brain;
namespace ledger = swarm::ledger;
namespace sim = swarm::sim;
using nlohmann::json;

struct Crash {
  swarm::types::AgentId id = 0;
  double at_s = 0.0;
  bool announced = false;  ///< --fail: the agent says so (an emergency landing) before it stops
};

bool ParseCrash(const std::string& text, Crash* c) {
  const auto at = text.find('@');
  if (at == std::string::npos) return false;
  try {
    size_t used = 0;
    const int id = std::stoi(text.substr(0, at), &used);
    if (used != at || id < 1 || id > 65535) return false;
    const std::string t = text.substr(at + 1);
    c->at_s = std::stod(t, &used);
    if (used != t.size() || c->at_s < 0.0) return false;
    c->id = static_cast<swarm::types::AgentId>(id);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// The two airborne agents that came closest: who, when, in which modes and where.
json ClosestJson(const sim::MissionSim::Closest& c) {
  if (c.a == swarm::types::kNoAgent) return json();
  const auto at = [](const Eigen::Vector3d& p) { return json::array({p.x(), p.y(), p.z()}); };
  return {{"agents", {c.a, c.b}},
          {"mission_time_s", c.mission_time_s},
          {"modes", {swarm::types::ToString(c.mode_a), swarm::types::ToString(c.mode_b)}},
          {"p_enu_m", {at(c.p_a), at(c.p_b)}}};
}

struct Options {
  std::string scenario_path;
  std::uint64_t seed = 1;
  double loss = 0.0, duplicate = 0.0, max_s = 0.0, progress_s = 60.0;
  std::vector<std::string> crashes, failures;
  bool quiet = false, trace = false;
};

void AddOptions(CLI::App* cli, Options* o) {
  cli->add_option("--scenario", o->scenario_path, "scenario file (YAML)")->required();
  cli->add_option("--seed", o->seed, "seed of the run (network, sensors, elections)");
  cli->add_option("--loss", o->loss, "probability a message copy is lost")
      ->check(CLI::Range(0.0, 0.9));
  cli->add_option("--duplicate", o->duplicate, "probability a message copy is duplicated")
      ->check(CLI::Range(0.0, 0.9));
  cli->add_option("--crash", o->crashes,
                  "kill agent ID silently at mission time T seconds: ID@T (repeatable)");
  cli->add_option("--fail", o->failures,
                  "agent ID fails at mission time T seconds and says so: ID@T (repeatable)");
  cli->add_option("--max-time", o->max_s,
                  "mission seconds before giving up (default: the scenario's)");
  cli->add_option("--progress", o->progress_s, "mission seconds between progress lines");
  cli->add_flag("--quiet", o->quiet, "only the JSON result");
  cli->add_flag("--trace", o->trace, "print every agent's mode changes");
}

// The --crash and --fail options as a plan; false (said on stderr) when one is malformed or
// names no agent of the scenario.
bool PlanCrashes(const Options& o,
                 const swarm::mission::Scenario& scenario,
                 std::vector<Crash>* plan) {
  for (const auto& [option, list] : {std::pair{"--crash", &o.crashes}, {"--fail", &o.failures}}) {
    for (const auto& c : *list) {
      Crash k;
      k.announced = list == &o.failures;
      if (!ParseCrash(c, &k) || scenario.FindAgent(k.id) == nullptr) {
        std::cerr << option << ": expected ID@SECONDS with an agent of the scenario (got " << c
                  << ")\n";
        return false;
      }
      plan->push_back(k);
    }
  }
  return true;
}

// One run: the simulation stepped until the mission is complete or the limit, with the
// planned crashes, the mode trace and the progress lines.
class Run {
 public:
  Run(const Options& o, const swarm::mission::Scenario& scenario, std::vector<Crash> plan)
      : o_(o), scenario_(scenario), plan_(std::move(plan)), sim_(scenario, Params(o), o.seed) {}
  bool Fly();  ///< true when the mission completed
  const sim::MissionSim& sim() const { return sim_; }

 private:
  static sim::MissionSimParams Params(const Options& o) {
    sim::MissionSimParams params;
    params.network.loss = o.loss;
    params.network.duplicate = o.duplicate;
    return params;
  }
  void Trace();
  void Crashes();
  void Progress();

  const Options& o_;
  const swarm::mission::Scenario& scenario_;
  std::vector<Crash> plan_;
  sim::MissionSim sim_;
  std::map<swarm::types::AgentId, swarm::types::Mode> modes_;
  double next_progress_ = 0.0;
};

void Run::Trace() {
  for (auto id : sim_.ids()) {
    if (!sim_.Alive(id)) continue;
    const auto m = sim_.agent(id).brain().mode();
    if (modes_.count(id) && modes_[id] == m) continue;
    modes_[id] = m;
    const auto& p = sim_.agent(id).vehicle().quadrotor().state().body.p_W;
    std::printf("t=%7.1f s  agent %u %s at (%.0f, %.0f, %.0f)\n", sim_.mission_time(), id,
                swarm::types::ToString(m), p.x(), p.y(), p.z());
  }
}

void Run::Crashes() {
  for (auto& c : plan_) {
    if (c.id == 0 || sim_.mission_time() < c.at_s) continue;
    if (c.announced) {
      sim_.Fail(c.id, "swarm_sim --fail");
    } else {
      sim_.Crash(c.id);
    }
    if (!o_.quiet) {
      std::printf("t=%7.1f s  agent %u %s\n", sim_.mission_time(), c.id,
                  c.announced ? "fails (announced)" : "killed");
    }
    c.id = 0;
  }
}

void Run::Progress() {
  const auto& tr = sim_.tracker();
  if (o_.quiet || sim_.mission_time() < next_progress_) return;
  std::printf(
      "t=%7.1f s  coverage %5.1f %%  survivors found %d/%zu rescued %d  alive %d  "
      "leader %u term %u\n",
      sim_.mission_time(), 100.0 * tr.coverage(), tr.TrueSurvivorsFound(),
      scenario_.survivors.size(), tr.TrueSurvivorsRescued(), tr.AgentsAlive(), tr.leader(),
      tr.term());
  std::fflush(stdout);
  next_progress_ += o_.progress_s;
}

bool Run::Fly() {
  const double limit = o_.max_s > 0.0 ? o_.max_s : scenario_.max_duration_s + 600.0;
  while (sim_.mission_time() < limit) {
    sim_.Step();
    if (o_.trace) Trace();
    Crashes();
    Progress();
    if (sim_.tracker().MissionComplete()) return true;
  }
  return false;
}

json AllocationsJson(const sim::MissionSim& sim) {
  json out = json::array();
  for (const auto& a : sim.allocations()) {
    json as;
    for (const auto& x : a.assignments)
      as.push_back({{"agent", x.agent_id}, {"regions", x.regions.size()}});
    out.push_back({{"issuer", a.issuer_id},
                   {"term", a.term},
                   {"version", a.version},
                   {"mission_time_s", a.mission_time_s},
                   {"assignments", as}});
  }
  return out;
}

// The run's result: the verdict, the ledger's figures, the allocations, the safety figures
// and every agent's last state.
json ResultJson(const Options& o,
                const swarm::mission::Scenario& scenario,
                const sim::MissionSim& sim,
                const ledger::Verdict& verdict,
                bool complete,
                double wall_s) {
  const auto& tr = sim.tracker();
  int leaders_violations = 0;
  for (const auto& [term, who] : sim.leaders_by_term()) {
    if (who.size() > 1) ++leaders_violations;
  }
  json out = {
      {"scenario", scenario.name},
      {"seed", o.seed},
      {"outcome", ledger::ToString(verdict.outcome)},
      {"complete", verdict.outcome == ledger::Outcome::kComplete},
      {"ended", complete},
      {"reasons", app::ToJson(verdict)["reasons"]},
      {"mission_time_s", sim.mission_time()},
      {"search_complete_s", tr.search_complete_s() ? json(*tr.search_complete_s()) : json()},
      {"search_ended_short_s", tr.search_ended_s() ? json(*tr.search_ended_s()) : json()},
      {"coverage", tr.coverage()},
      {"survivors", scenario.survivors.size()},
      {"survivors_found", tr.TrueSurvivorsFound()},
      {"false_reports", tr.FalseReports()},
      {"survivors_rescued", tr.TrueSurvivorsRescued()},
      {"reports_rescued", tr.SurvivorsRescued()},
      {"detections", tr.detections().size()},
      {"duplicate_detections", tr.duplicate_detections()},
      {"implausible_coverage_claims", tr.implausible_coverage_claims()},
      {"implausible_coverage_held", tr.implausible_coverage_held()},
      {"agents_implausible_coverage_claims", AgentsImplausibleClaims(sim)},
      {"allocations", AllocationsJson(sim)},
      {"terms_with_two_leaders", leaders_violations},
      {"min_separation_m", sim.min_separation_m()},
      {"closest_pair", ClosestJson(sim.closest())},
      {"partition_ok", sim.partition_violations() == 0},
      {"wall_s", wall_s}};
  for (const auto& [id, st] : tr.agents()) {
    out["agents"].push_back({{"id", id},
                             {"mode", swarm::types::ToString(st.mode)},
                             {"alive", sim.Alive(id)},
                             {"battery_soc", st.battery_soc},
                             {"p_enu_m", {st.p_W.x(), st.p_W.y(), st.p_W.z()}}});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"swarmsar deterministic mission simulation"};
  Options o;
  AddOptions(&cli, &o);
  if (const auto rc = app::ParseCommandLine(&cli, argc, argv)) return *rc;
  swarm::mission::Scenario scenario;
  std::vector<Crash> plan;
  if (!app::LoadScenarioOrReport(o.scenario_path, &scenario) || !PlanCrashes(o, scenario, &plan)) {
    return app::kExitUsage;
  }
  const double wall0 = app::MonotonicNowS();
  Run run(o, scenario, std::move(plan));
  const bool complete = run.Fly();
  const sim::MissionSim& sim = run.sim();
  const ledger::Verdict verdict =
      ledger::Judge(scenario, sim.tracker(), {complete, sim.mission_time(), true});
  const json out = ResultJson(o, scenario, sim, verdict, complete, app::MonotonicNowS() - wall0);
  if (!o.quiet) {
    std::printf("mission %s\n", ledger::ToString(verdict.outcome));
    for (const auto& r : verdict.reasons) std::printf("  %s: %s\n", r.code.c_str(), r.text.c_str());
    std::fflush(stdout);
  }
  std::cout << out.dump(2) << "\n";
  return ledger::ExitCode(verdict.outcome);
}
