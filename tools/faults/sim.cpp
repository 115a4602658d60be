// swarm_faults sim: a campaign over seeds in deterministic simulation, in parallel, with a
// JSON verdict, a human summary and, for every failing seed, the command that replays it.
#include "sim.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "campaign_file.hpp"
#include "stats.hpp"
#include "swarm/app/process.hpp"

namespace swarm::faults {

namespace {

using nlohmann::json;

// What a campaign in simulation checks of each run.
const std::vector<campaign::Invariant> kChecked = {
    campaign::Invariant::kOneLeaderPerTerm, campaign::Invariant::kLeaderWithinBound,
    campaign::Invariant::kCellsHeld,        campaign::Invariant::kDetectionDelivered,
    campaign::Invariant::kNoCollision,      campaign::Invariant::kMissionCompletes};

json RunJson(const campaign::RunResult& r) {
  json faults = json::array();
  for (const auto& f : r.faults) {
    faults.push_back({{"action", campaign::ToString(f.fault.action)},
                      {"at_s", f.fault.at_s},
                      {"target", f.target},
                      {"applied", f.applied},
                      {"what", f.what}});
  }
  json violations = json::array();
  for (const auto& v : r.violations) {
    violations.push_back({{"invariant", campaign::ToString(v.invariant)},
                          {"detail", v.detail},
                          {"mission_time_s", v.mission_time_s}});
  }
  return {{"seed", r.seed},
          {"completed", r.completed},
          {"mission_time_s", r.mission_time_s},
          {"loss", r.loss},
          {"duplicate", r.duplicate},
          {"coverage", r.coverage},
          {"survivors_found", r.survivors_found},
          {"survivors_rescued", r.survivors_rescued},
          {"search_s", r.search_s >= 0.0 ? json(r.search_s) : json()},
          {"min_separation_m", r.min_separation_m},
          {"outcome", r.outcome},
          {"faults", faults},
          {"violations", violations},
          {"detect_s", r.metrics.detect_s},
          {"elect_s", r.metrics.elect_s},
          {"reallocate_s", r.metrics.reallocate_s},
          {"reallocate_with_quorum_s", r.metrics.reallocate_with_quorum_s},
          {"coverage_lost", r.metrics.coverage_lost},
          {"duplicate_survivor_reports", r.metrics.duplicate_survivor_reports}};
}

// What the runs add up to, for the verdict and the summary.
struct Tally {
  std::map<std::string, int> by_invariant, applied, outcomes;
  std::vector<double> detect, elect, realloc, realloc_q, lost, search, separation, rescued;
  int duplicates = 0, completed = 0, short_of_area = 0;
  json failing_runs = json::array();
};

void Append(std::vector<double>* to, const std::vector<double>& from) {
  to->insert(to->end(), from.begin(), from.end());
}

Tally Add(const std::vector<campaign::RunResult>& results, const std::string& replay_base) {
  Tally t;
  for (const auto i : kChecked) t.by_invariant[campaign::ToString(i)] = 0;
  for (const auto& r : results) {
    for (const auto& f : r.faults) {
      if (f.applied) ++t.applied[campaign::ToString(f.fault.action)];
    }
    Append(&t.detect, r.metrics.detect_s);
    Append(&t.elect, r.metrics.elect_s);
    Append(&t.realloc, r.metrics.reallocate_s);
    Append(&t.realloc_q, r.metrics.reallocate_with_quorum_s);
    Append(&t.lost, r.metrics.coverage_lost);
    t.duplicates += r.metrics.duplicate_survivor_reports > 0;
    if (r.search_s >= 0.0) t.search.push_back(r.search_s);
    t.separation.push_back(r.min_separation_m);
    t.rescued.push_back(r.survivors_rescued);
    ++t.outcomes[r.outcome];
    t.completed += r.completed;
    t.short_of_area += r.completed && r.coverage < 1.0;
    if (r.violations.empty()) continue;
    for (const auto& v : r.violations) ++t.by_invariant[campaign::ToString(v.invariant)];
    json j = RunJson(r);
    j["replay"] = replay_base + " --seed " + std::to_string(r.seed) + " --verbose";
    t.failing_runs.push_back(j);
  }
  return t;
}

// The seeds to fly: the one replayed, or a run of them from the first.
std::vector<std::uint64_t> Seeds(const SimOptions& o, const CampaignFile& file) {
  std::vector<std::uint64_t> seeds;
  if (o.seed) {
    seeds.push_back(*o.seed);
  } else {
    const int n = o.seeds > 0 ? o.seeds : file.seeds;
    for (int k = 0; k < n; ++k) seeds.push_back(o.first_seed + static_cast<std::uint64_t>(k));
  }
  return seeds;
}

// The seeds flown on `jobs` threads, with a progress line every 2 s; stopped by a signal, only
// those that ran are kept (`seeds` with them).
std::vector<campaign::RunResult> FlySeeds(const mission::Scenario& scenario,
                                          const campaign::Campaign& campaign,
                                          int jobs,
                                          bool quiet,
                                          std::vector<std::uint64_t>* seeds) {
  const std::size_t n = seeds->size();
  std::vector<campaign::RunResult> results(n);
  std::atomic<std::size_t> next{0}, done{0}, failing{0};
  std::mutex print;
  const double t0 = app::MonotonicNowS();
  double next_progress = t0 + 2.0;
  std::vector<char> ran(n, 0);
  auto worker = [&] {
    for (std::size_t k = next++; k < n && !app::StopRequested(); k = next++) {
      results[k] = campaign::RunCampaignSeed(scenario, campaign, (*seeds)[k]);
      ran[k] = 1;
      if (!results[k].violations.empty()) ++failing;
      ++done;
      std::lock_guard<std::mutex> lock(print);
      const double now = app::MonotonicNowS();
      if (!quiet && (now >= next_progress || done == n)) {
        std::printf("  %zu/%zu seeds, %zu failing, %.1f s\n", done.load(), n, failing.load(),
                    now - t0);
        std::fflush(stdout);
        next_progress = now + 2.0;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (!app::StopRequested()) return results;
  std::vector<campaign::RunResult> kept;
  std::vector<std::uint64_t> kept_seeds;
  for (std::size_t k = 0; k < n; ++k) {
    if (!ran[k]) continue;
    kept.push_back(results[k]);
    kept_seeds.push_back((*seeds)[k]);
  }
  std::cout << "stopped by signal " << app::StopSignal() << " after " << kept.size()
            << " seed(s); the verdict covers those" << std::endl;
  *seeds = std::move(kept_seeds);
  return kept;
}

json Metrics(const Tally& t) {
  return {{"detect_s", Stats(t.detect)},
          {"elect_s", Stats(t.elect)},
          {"reallocate_s", Stats(t.realloc)},
          {"reallocate_with_quorum_s", Stats(t.realloc_q)},
          {"coverage_lost_percent", Stats(t.lost, 100.0)}};
}

// What verdict.json says of the campaign.
struct Run {
  const SimOptions* o = nullptr;
  const CampaignFile* file = nullptr;
  const mission::Scenario* scenario = nullptr;
  std::string scenario_path;
  std::vector<std::uint64_t> seeds;
  int jobs = 1;
  double elapsed_s = 0.0;
};

json VerdictJson(const Run& run, const Tally& t) {
  const double scale = run.scenario->time_scale > 0.0 ? run.scenario->time_scale : 1.0;
  return {{"campaign", run.file->campaign.name},
          {"campaign_file", run.o->campaign},
          {"scenario", run.scenario->name},
          {"scenario_file", run.scenario_path},
          {"time_scale", scale},
          {"seeds", run.seeds.size()},
          {"first_seed", run.seeds.front()},
          {"jobs", run.jobs},
          {"elapsed_s", run.elapsed_s},
          {"passed", t.failing_runs.empty()},
          {"failing_seeds", t.failing_runs.size()},
          {"completed_runs", t.completed},
          {"completed_short_of_the_area", t.short_of_area},
          {"runs_with_duplicate_survivor_reports", t.duplicates},
          {"outcomes", t.outcomes},
          {"search_s", Stats(t.search)},
          {"min_separation_m", Stats(t.separation)},
          {"survivors_rescued", Stats(t.rescued)},
          {"faults_applied", t.applied},
          {"violations_by_invariant", t.by_invariant},
          {"metrics_protocol_s", Metrics(t)},
          {"failing", t.failing_runs}};
}

void PrintSummary(const Run& run, const Tally& t) {
  std::printf("\ncampaign %s on %s: %zu seed(s) in %.1f s (%d job(s)): %s\n",
              run.file->campaign.name.c_str(), run.scenario->name.c_str(), run.seeds.size(),
              run.elapsed_s, run.jobs,
              t.failing_runs.empty()
                  ? "every invariant held"
                  : (std::to_string(t.failing_runs.size()) + " failing").c_str());
  std::string faults;
  for (const auto& [name, n] : t.applied) faults += " " + name + " " + std::to_string(n);
  std::printf("  faults applied:%s\n", faults.empty() ? " none" : faults.c_str());
  std::printf(
      "  completed: %d of %zu runs (%d with the search ended short: no searcher left able); "
      "runs with two reports of one survivor: %d\n",
      t.completed, run.seeds.size(), t.short_of_area, t.duplicates);
  std::string verdicts;
  for (const auto& [name, n] : t.outcomes) verdicts += " " + name + " " + std::to_string(n);
  std::printf("  outcomes:%s\n", verdicts.c_str());
  std::printf("  search complete (mission s): %s\n", StatsLine(Stats(t.search), "s").c_str());
  std::printf("  min separation: %s\n", StatsLine(Stats(t.separation), "m").c_str());
  std::printf("  survivors rescued per run: %s\n", StatsLine(Stats(t.rescued), "").c_str());
  std::printf("  invariants violated:");
  for (const auto& [name, n] : t.by_invariant) std::printf(" %s %d", name.c_str(), n);
  const json metrics = Metrics(t);
  std::printf("\n  recovery, protocol (wall) seconds; at time scale 1 the same:\n");
  std::printf("    failure detected by every peer: %s\n",
              StatsLine(metrics["detect_s"], "s").c_str());
  std::printf("    leader again:                   %s\n",
              StatsLine(metrics["elect_s"], "s").c_str());
  std::printf("    area re-allocated:              %s\n",
              StatsLine(metrics["reallocate_s"], "s").c_str());
  std::printf("      counting time with a quorum:  %s\n",
              StatsLine(metrics["reallocate_with_quorum_s"], "s").c_str());
  std::printf("    coverage lost with an agent:    %s\n",
              StatsLine(metrics["coverage_lost_percent"], "% of the area").c_str());
}

// --verbose: every run, its faults, recovery figures and violations.
void PrintRuns(const std::vector<campaign::RunResult>& results) {
  auto list = [](const std::vector<double>& v) {
    std::string out;
    for (double x : v) out += (out.empty() ? "" : " ") + std::to_string(x).substr(0, 5);
    return out.empty() ? std::string("-") : out;
  };
  for (const auto& r : results) {
    std::printf(
        "\nseed %llu: %s at %.1f s, coverage %.3f, %d survivors found, loss %.3f, "
        "duplication %.3f\n",
        static_cast<unsigned long long>(r.seed), r.completed ? "complete" : "NOT complete",
        r.mission_time_s, r.coverage, r.survivors_found, r.loss, r.duplicate);
    for (const auto& f : r.faults) {
      std::printf("  t=%7.1f s %-14s %s\n", f.fault.at_s, campaign::ToString(f.fault.action),
                  f.what.c_str());
    }
    std::printf(
        "  detected %s | leader again %s | re-allocated %s, counting time with a quorum %s "
        "(protocol s)\n",
        list(r.metrics.detect_s).c_str(), list(r.metrics.elect_s).c_str(),
        list(r.metrics.reallocate_s).c_str(), list(r.metrics.reallocate_with_quorum_s).c_str());
    for (const auto& v : r.violations) {
      std::printf("  VIOLATION %s at %.1f s: %s\n", campaign::ToString(v.invariant),
                  v.mission_time_s, v.detail.c_str());
    }
  }
}

void PrintFailing(const json& failing_runs) {
  if (failing_runs.empty()) return;
  std::printf("\nfailing seeds (each line replays one exactly):\n");
  for (const auto& f : failing_runs) {
    std::printf("  %s    # %s\n", f["replay"].get<std::string>().c_str(),
                f["violations"][0]["invariant"].get<std::string>().c_str());
  }
}

}  // namespace

int RunSim(const SimOptions& o) {
  CampaignFile file;
  mission::Scenario scenario;
  Run run;
  if (!LoadCampaignAndScenario(o.campaign, o.scenario, &file, &scenario, &run.scenario_path)) {
    return app::kExitUsage;
  }
  run.o = &o;
  run.file = &file;
  run.scenario = &scenario;
  run.seeds = Seeds(o, file);
  const std::string out_dir = o.out.empty() ? DefaultOut(file.campaign.name) : o.out;
  std::string error;
  if (!app::MakeDirs(out_dir, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  run.jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(run.seeds.size())));
  std::cout << "campaign " << file.campaign.name << " on " << scenario.name << " ("
            << run.scenario_path << "): " << run.seeds.size() << " seed(s) from "
            << run.seeds.front() << ", " << run.jobs << " job(s); verdict in " << out_dir
            << std::endl;
  const double t0 = app::MonotonicNowS();
  const auto results = FlySeeds(scenario, file.campaign, run.jobs, o.quiet, &run.seeds);
  run.elapsed_s = app::MonotonicNowS() - t0;
  if (run.seeds.empty()) return app::kExitFailure;  // stopped before any seed ran
  const Tally t = Add(results, "swarm_faults sim --campaign " + o.campaign +
                                   (o.scenario.empty() ? "" : " --scenario " + o.scenario));
  std::ofstream(out_dir + "/verdict.json") << VerdictJson(run, t).dump(2) << "\n";
  if (o.seed) std::ofstream(out_dir + "/run.json") << RunJson(results.front()).dump(2) << "\n";
  PrintSummary(run, t);
  if (o.verbose) PrintRuns(results);
  PrintFailing(t.failing_runs);
  std::printf("verdict: %s/verdict.json\n", out_dir.c_str());
  return t.failing_runs.empty() ? app::kExitOk : kExitViolation;
}

}  // namespace swarm::faults
