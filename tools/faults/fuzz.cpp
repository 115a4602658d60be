// swarm_faults fuzz: random valid scenarios flown in deterministic simulation.
#include "fuzz.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "sim.hpp"
#include "stats.hpp"
#include "swarm/app/json.hpp"
#include "swarm/app/process.hpp"
#include "swarm/brain/brain.hpp"
#include "swarm/campaign/campaign.hpp"
#include "swarm/ledger/verdict.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/sim/mission_sim.hpp"

namespace swarm::faults {
namespace {

using nlohmann::json;

using campaign::Invariant;
using campaign::Violation;

struct FuzzResult {
  std::uint64_t seed = 0;
  std::string yaml;
  std::string summary;  // area, agents, strategy, wind: what kind of scenario it was
  std::string kind;     // its strategy, and "one pack" without a crew swapping packs
  std::vector<Violation> violations;
  std::string outcome;
  double search_s = -1.0, bound_s = -1.0, mission_s = 0.0, min_separation_m = 0.0, wall_s = 0.0;
  int survivors = 0, found = 0, rescued = 0;
};

// What each verdict reason breaks, of the fuzzer's invariants.
Invariant InvariantOf(const std::string& code) {
  if (code == "agent_failed") return Invariant::kNoHealthyCrash;
  if (code == "agent_lost" || code == "agent_missing") return Invariant::kNoHealthyLoss;
  if (code == "unreported_survivor") return Invariant::kEverySurvivorReported;
  if (code == "timeout") return Invariant::kNoStall;  // the mission never ended
  return Invariant::kMissionCompletes;                // coverage, unserved_report, rescue_exhausted
}

// What the fuzzer checks of each scenario.
const std::vector<Invariant> kChecked = {
    Invariant::kScenarioValid,         Invariant::kNoStall,         Invariant::kMissionCompletes,
    Invariant::kEverySurvivorReported, Invariant::kNoHealthyCrash,  Invariant::kNoHealthyLoss,
    Invariant::kMinSeparation,         Invariant::kOneLeaderPerTerm};

std::string Describe(const mission::Scenario& sc) {
  int searchers = 0;
  for (const auto& a : sc.agents) searchers += a.role == types::Role::kSearch;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%zu vertices, %.2f km2, %d searcher(s) + %d rescuer(s), %s, wind %.1f m/s%s, %zu "
                "peak(s), %zu survivor(s)",
                sc.area_W.size(), planning::Area(sc.area_W) / 1e6, searchers,
                static_cast<int>(sc.agents.size()) - searchers, mission::ToString(sc.strategy),
                sc.wind.speed_20ft_m_s, sc.wind.turbulence ? " turbulent" : "", sc.terrain.size(),
                sc.survivors.size());
  return buf;
}

FuzzResult RunOne(std::uint64_t seed, const FuzzOptions& o) {
  const double wall0 = app::MonotonicNowS();
  FuzzResult r;
  r.seed = seed;
  r.yaml = mission::RandomScenarioYaml(seed, o.generator);
  mission::Scenario sc;
  try {
    sc = mission::ParseScenario(r.yaml, "random_" + std::to_string(seed) + ".yaml");
  } catch (const std::exception& e) {
    r.violations.push_back({Invariant::kScenarioValid, e.what()});
    return r;
  }
  r.summary = Describe(sc);
  r.kind =
      std::string(mission::ToString(sc.strategy)) + (sc.battery_swap_s > 0.0 ? "" : ", one pack");
  sim::MissionSim sim(sc, {}, seed);
  const bool ended = sim.Run(sc.max_duration_s + 600.0);
  const auto& tr = sim.tracker();
  const ledger::Verdict v = ledger::Judge(sc, tr, {ended, sim.mission_time(), true});
  r.outcome = ledger::ToString(v.outcome);
  for (const auto& reason : v.reasons) {
    r.violations.push_back({InvariantOf(reason.code), reason.code + ": " + reason.text});
  }
  r.min_separation_m = sim.min_separation_m();
  if (r.min_separation_m < o.min_separation_m) {
    const auto& c = sim.closest();
    char buf[200];
    std::snprintf(buf, sizeof buf, "agents %u (%s) and %u (%s) came within %.2f m at %.0f s", c.a,
                  types::ToString(c.mode_a), c.b, types::ToString(c.mode_b), r.min_separation_m,
                  c.mission_time_s);
    r.violations.push_back({Invariant::kMinSeparation, buf});
  }
  for (const auto& [term, leaders] : sim.leaders_by_term()) {
    if (leaders.size() > 1) {
      r.violations.push_back(
          {Invariant::kOneLeaderPerTerm,
           "term " + std::to_string(term) + " had " + std::to_string(leaders.size()) + " leaders"});
    }
  }
  r.search_s = tr.search_complete_s().value_or(-1.0);
  r.bound_s = brain::SearchLowerBoundS(sc);
  r.mission_s = sim.mission_time();
  r.survivors = static_cast<int>(sc.survivors.size());
  r.found = tr.TrueSurvivorsFound();
  r.rescued = tr.TrueSurvivorsRescued();
  r.wall_s = app::MonotonicNowS() - wall0;
  return r;
}

json ResultJson(const FuzzResult& r, const std::string& file) {
  json v = json::array();
  for (const auto& x : r.violations)
    v.push_back({{"invariant", campaign::ToString(x.invariant)}, {"detail", x.detail}});
  return {{"seed", r.seed},
          {"scenario", r.summary},
          {"outcome", r.outcome},
          {"violations", v},
          {"search_s", r.search_s},
          {"search_bound_s", r.bound_s},
          {"mission_s", r.mission_s},
          {"min_separation_m", r.min_separation_m},
          {"survivors", r.survivors},
          {"found", r.found},
          {"rescued", r.rescued},
          {"wall_s", r.wall_s},
          {"scenario_file", file},
          {"replay", "swarm_sim --scenario " + file + " --seed " + std::to_string(r.seed)}};
}

// The runs whose search took longest against its bound, slowest first, at most `n`: the
// outliers a percentile hides, each written out with its replay like a failing run.
constexpr std::size_t kSlowestKept = 5;
std::vector<std::size_t> Slowest(const std::vector<FuzzResult>& results,
                                 const std::vector<char>& ran,
                                 std::size_t n) {
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < results.size(); ++k) {
    if (ran[k] && results[k].search_s > 0.0 && results[k].bound_s > 0.0) idx.push_back(k);
  }
  const auto ratio = [&](std::size_t k) { return results[k].search_s / results[k].bound_s; };
  std::stable_sort(idx.begin(), idx.end(),
                   [&](std::size_t a, std::size_t b) { return ratio(a) > ratio(b); });
  idx.resize(std::min(idx.size(), n));
  return idx;
}

// Each kind of scenario's figures.
json ByKind(const std::map<std::string, std::vector<double>>& by_kind) {
  json out = json::object();
  for (const auto& [kind, values] : by_kind) out[kind] = Stats(values);
  return out;
}

// The campaign's figures, failing runs and slowest ones (indices into results), over the
// scenarios that ran.
json Verdict(const std::vector<std::uint64_t>& seeds,
             const std::vector<FuzzResult>& results,
             const std::vector<char>& ran,
             const std::vector<std::size_t>& slowest,
             const std::function<std::string(std::uint64_t)>& file_of) {
  std::map<std::string, int> by_invariant;
  for (const auto i : kChecked) by_invariant[campaign::ToString(i)] = 0;
  std::vector<double> ratio, separation, wall;
  std::map<std::string, std::vector<double>> ratio_by_kind;
  int runs = 0, found = 0, survivors = 0, rescued = 0;
  json failing_runs = json::array();
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    if (!ran[k]) continue;
    const FuzzResult& r = results[k];
    ++runs;
    if (r.search_s > 0.0 && r.bound_s > 0.0) {
      ratio.push_back(r.search_s / r.bound_s);
      ratio_by_kind[r.kind].push_back(r.search_s / r.bound_s);
    }
    if (r.min_separation_m < 1e8) separation.push_back(r.min_separation_m);
    wall.push_back(r.wall_s);
    found += r.found;
    survivors += r.survivors;
    rescued += r.rescued;
    std::set<std::string> hit;
    for (const auto& v : r.violations) hit.insert(campaign::ToString(v.invariant));
    for (const auto& h : hit) ++by_invariant[h];
    if (!r.violations.empty()) failing_runs.push_back(ResultJson(r, file_of(r.seed)));
  }
  json slowest_runs = json::array();
  for (const std::size_t k : slowest) {
    json run = ResultJson(results[k], file_of(results[k].seed));
    run["kind"] = results[k].kind;
    run["search_over_bound"] = results[k].search_s / results[k].bound_s;
    slowest_runs.push_back(std::move(run));
  }
  return {{"scenarios", runs},
          {"first_seed", seeds.front()},
          {"failing", failing_runs.size()},
          {"violations_by_invariant", by_invariant},
          {"survivors", survivors},
          {"survivors_found", found},
          {"survivors_rescued", rescued},
          {"search_time_over_bound", Stats(ratio)},
          {"search_time_over_bound_by_kind", ByKind(ratio_by_kind)},
          {"min_separation_m", Stats(separation)},
          {"wall_s_per_scenario", Stats(wall)},
          {"failing_runs", failing_runs},
          {"slowest_runs", slowest_runs}};
}

void PrintVerdict(const json& v) {
  std::cout << "fuzz: " << v["scenarios"] << " scenario(s), " << v["failing"]
            << " failing; survivors " << v["survivors_found"] << "/" << v["survivors"] << " found, "
            << v["survivors_rescued"] << " rescued\n";
  for (const auto& [name, n] : v["violations_by_invariant"].items()) {
    std::cout << "  " << (n.get<int>() == 0 ? "ok  " : "FAIL") << " " << name << ": " << n << "\n";
  }
  std::cout << "  search time / bound: " << StatsLine(v["search_time_over_bound"], "") << "\n";
  for (const auto& [kind, stats] : v["search_time_over_bound_by_kind"].items()) {
    std::cout << "    " << kind << ": " << StatsLine(stats, "") << "\n";
  }
  std::cout << "  min separation: " << StatsLine(v["min_separation_m"], "m") << "\n";
  if (!v["slowest_runs"].empty()) std::cout << "  slowest searches against their bound:\n";
  for (const auto& r : v["slowest_runs"]) {
    std::printf("    %.2f x  seed %llu (%s): %s\n", r["search_over_bound"].get<double>(),
                static_cast<unsigned long long>(r["seed"].get<std::uint64_t>()),
                r["kind"].get<std::string>().c_str(), r["replay"].get<std::string>().c_str());
  }
}

// Whether a run broke an invariant of `require` (any, if it is empty); says which held.
bool RequiredBroken(const std::vector<FuzzResult>& results,
                    const std::vector<std::string>& require) {
  bool broken = false;
  for (const auto& r : results) {
    for (const auto& v : r.violations) {
      broken = broken || require.empty() ||
               std::find(require.begin(), require.end(), campaign::ToString(v.invariant)) !=
                   require.end();
    }
  }
  if (!require.empty()) {
    std::cout << "required: " << (broken ? "VIOLATED" : "held") << " (";
    for (size_t k = 0; k < require.size(); ++k) std::cout << (k ? ", " : "") << require[k];
    std::cout << ")" << std::endl;
  }
  return broken;
}

// The generator's bounds and the --require names valid; else false, said on stderr.
bool CheckOptions(const FuzzOptions& o) {
  std::string error;
  if (!o.generator.IsValid(&error)) {
    std::cerr << "swarm_faults fuzz: " << error << "\n";
    return false;
  }
  for (const auto& name : o.require) {
    const auto known = campaign::InvariantFromString(name);
    if (!known || std::find(kChecked.begin(), kChecked.end(), *known) == kChecked.end()) {
      std::cerr << "swarm_faults fuzz: --require: no invariant '" << name << "' (one of:";
      for (const auto i : kChecked) std::cerr << " " << campaign::ToString(i);
      std::cerr << ")\n";
      return false;
    }
  }
  return true;
}

// The scenarios' seeds: the one replayed, or --count of them from the first.
std::vector<std::uint64_t> Seeds(const FuzzOptions& o) {
  std::vector<std::uint64_t> seeds;
  if (o.seed) {
    seeds.push_back(*o.seed);
  } else {
    for (int k = 0; k < o.count; ++k) seeds.push_back(o.first_seed + static_cast<std::uint64_t>(k));
  }
  return seeds;
}

}  // namespace

int RunFuzz(const FuzzOptions& o) {
  if (!CheckOptions(o)) return app::kExitUsage;
  const std::vector<std::uint64_t> seeds = Seeds(o);
  std::string error;
  const std::string out_dir = o.out.empty() ? DefaultOut("fuzz") : o.out;
  if (!app::MakeDirs(out_dir, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(seeds.size())));
  std::cout << "fuzz: " << seeds.size() << " random scenario(s) from seed " << seeds.front() << ", "
            << jobs << " job(s); verdict in " << out_dir << std::endl;
  std::vector<FuzzResult> results(seeds.size());
  std::vector<char> ran(seeds.size(), 0);
  std::atomic<std::size_t> next{0}, done{0}, failing{0};
  std::mutex print;
  const double t0 = app::MonotonicNowS();
  auto file_of = [&](std::uint64_t seed) {
    return out_dir + "/random_" + std::to_string(seed) + ".yaml";
  };
  auto worker = [&] {
    for (std::size_t k = next++; k < seeds.size() && !app::StopRequested(); k = next++) {
      results[k] = RunOne(seeds[k], o);
      ran[k] = 1;
      ++done;
      std::lock_guard<std::mutex> lock(print);
      const FuzzResult& r = results[k];
      if (!r.violations.empty()) {
        ++failing;
        std::ofstream(file_of(r.seed)) << r.yaml;
        std::printf("  seed %llu FAILS (%s): %s\n", static_cast<unsigned long long>(r.seed),
                    r.summary.c_str(), r.outcome.c_str());
        for (const auto& v : r.violations)
          std::printf("    %s: %s\n", campaign::ToString(v.invariant), v.detail.c_str());
        std::printf("    replay: swarm_sim --scenario %s --seed %llu\n", file_of(r.seed).c_str(),
                    static_cast<unsigned long long>(r.seed));
      }
      if (!o.quiet && (done % 10 == 0 || done == seeds.size())) {
        std::printf("  %zu/%zu scenarios, %zu failing, %.0f s\n", done.load(), seeds.size(),
                    failing.load(), app::MonotonicNowS() - t0);
      }
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  const std::vector<std::size_t> slowest = Slowest(results, ran, kSlowestKept);
  for (const std::size_t k : slowest) std::ofstream(file_of(results[k].seed)) << results[k].yaml;
  const json verdict = Verdict(seeds, results, ran, slowest, file_of);
  std::ofstream(out_dir + "/fuzz.json") << verdict.dump(2) << "\n";
  PrintVerdict(verdict);
  std::cout << "verdict: " << out_dir << "/fuzz.json" << std::endl;
  if (app::StopRequested()) return app::kExitFailure;
  return RequiredBroken(results, o.require) ? kExitViolation : app::kExitOk;
}

}  // namespace swarm::faults
