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

}  // namespace

// Over 80 lines (the campaign's run loop with its progress and verdict): #23 (M13) moves the
// tools' plumbing into its own library and splits this there.
int RunSim(const SimOptions& o) {
  CampaignFile file;
  mission::Scenario scenario;
  std::string scenario_path;
  if (!LoadCampaignAndScenario(o.campaign, o.scenario, &file, &scenario, &scenario_path)) {
    return app::kExitUsage;
  }
  std::vector<std::uint64_t> seeds;
  if (o.seed) {
    seeds.push_back(*o.seed);
  } else {
    const int n = o.seeds > 0 ? o.seeds : file.seeds;
    for (int k = 0; k < n; ++k) seeds.push_back(o.first_seed + static_cast<std::uint64_t>(k));
  }
  const std::string out_dir = o.out.empty() ? DefaultOut(file.campaign.name) : o.out;
  std::string error;
  if (!app::MakeDirs(out_dir, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(seeds.size())));
  std::cout << "campaign " << file.campaign.name << " on " << scenario.name << " (" << scenario_path
            << "): " << seeds.size() << " seed(s) from " << seeds.front() << ", " << jobs
            << " job(s); verdict in " << out_dir << std::endl;

  std::vector<campaign::RunResult> results(seeds.size());
  std::atomic<std::size_t> next{0}, done{0}, failing{0};
  std::mutex print;
  const double t0 = app::MonotonicNowS();
  double next_progress = t0 + 2.0;
  std::vector<char> ran(seeds.size(), 0);
  auto worker = [&] {
    for (std::size_t k = next++; k < seeds.size() && !app::StopRequested(); k = next++) {
      results[k] = campaign::RunCampaignSeed(scenario, file.campaign, seeds[k]);
      ran[k] = 1;
      if (!results[k].violations.empty()) ++failing;
      ++done;
      std::lock_guard<std::mutex> lock(print);
      const double now = app::MonotonicNowS();
      if (!o.quiet && (now >= next_progress || done == seeds.size())) {
        std::printf("  %zu/%zu seeds, %zu failing, %.1f s\n", done.load(), seeds.size(),
                    failing.load(), now - t0);
        std::fflush(stdout);
        next_progress = now + 2.0;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  const double elapsed = app::MonotonicNowS() - t0;
  // Stopped by a signal: the verdict covers the seeds that ran.
  if (app::StopRequested()) {
    std::vector<campaign::RunResult> kept;
    std::vector<std::uint64_t> kept_seeds;
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      if (!ran[k]) continue;
      kept.push_back(results[k]);
      kept_seeds.push_back(seeds[k]);
    }
    std::cout << "stopped by signal " << app::StopSignal() << " after " << kept.size()
              << " seed(s); the verdict covers those" << std::endl;
    results = std::move(kept);
    seeds = std::move(kept_seeds);
    if (seeds.empty()) return app::kExitFailure;
  }

  // The verdict.
  std::map<std::string, int> by_invariant;
  for (const auto i : kChecked) by_invariant[campaign::ToString(i)] = 0;
  std::map<std::string, int> applied;
  std::vector<double> detect, elect, realloc, realloc_q, lost, search, separation, rescued;
  std::map<std::string, int> outcomes;
  int duplicates = 0, completed = 0, short_of_area = 0;
  json failing_runs = json::array();
  const std::string replay_base = "swarm_faults sim --campaign " + o.campaign +
                                  (o.scenario.empty() ? "" : " --scenario " + o.scenario);
  for (const auto& r : results) {
    for (const auto& f : r.faults) {
      if (f.applied) ++applied[campaign::ToString(f.fault.action)];
    }
    detect.insert(detect.end(), r.metrics.detect_s.begin(), r.metrics.detect_s.end());
    elect.insert(elect.end(), r.metrics.elect_s.begin(), r.metrics.elect_s.end());
    realloc.insert(realloc.end(), r.metrics.reallocate_s.begin(), r.metrics.reallocate_s.end());
    realloc_q.insert(realloc_q.end(), r.metrics.reallocate_with_quorum_s.begin(),
                     r.metrics.reallocate_with_quorum_s.end());
    lost.insert(lost.end(), r.metrics.coverage_lost.begin(), r.metrics.coverage_lost.end());
    duplicates += r.metrics.duplicate_survivor_reports > 0;
    if (r.search_s >= 0.0) search.push_back(r.search_s);
    separation.push_back(r.min_separation_m);
    rescued.push_back(r.survivors_rescued);
    ++outcomes[r.outcome];
    completed += r.completed;
    short_of_area += r.completed && r.coverage < 1.0;
    if (r.violations.empty()) continue;
    for (const auto& v : r.violations) ++by_invariant[campaign::ToString(v.invariant)];
    json j = RunJson(r);
    j["replay"] = replay_base + " --seed " + std::to_string(r.seed) + " --verbose";
    failing_runs.push_back(j);
  }
  const json metrics = {{"detect_s", Stats(detect)},
                        {"elect_s", Stats(elect)},
                        {"reallocate_s", Stats(realloc)},
                        {"reallocate_with_quorum_s", Stats(realloc_q)},
                        {"coverage_lost_percent", Stats(lost, 100.0)}};
  const double scale = scenario.time_scale > 0.0 ? scenario.time_scale : 1.0;
  const json verdict = {{"campaign", file.campaign.name},
                        {"campaign_file", o.campaign},
                        {"scenario", scenario.name},
                        {"scenario_file", scenario_path},
                        {"time_scale", scale},
                        {"seeds", seeds.size()},
                        {"first_seed", seeds.front()},
                        {"jobs", jobs},
                        {"elapsed_s", elapsed},
                        {"passed", failing_runs.empty()},
                        {"failing_seeds", failing_runs.size()},
                        {"completed_runs", completed},
                        {"completed_short_of_the_area", short_of_area},
                        {"runs_with_duplicate_survivor_reports", duplicates},
                        {"outcomes", outcomes},
                        {"search_s", Stats(search)},
                        {"min_separation_m", Stats(separation)},
                        {"survivors_rescued", Stats(rescued)},
                        {"faults_applied", applied},
                        {"violations_by_invariant", by_invariant},
                        {"metrics_protocol_s", metrics},
                        {"failing", failing_runs}};
  std::ofstream(out_dir + "/verdict.json") << verdict.dump(2) << "\n";
  if (o.seed) std::ofstream(out_dir + "/run.json") << RunJson(results.front()).dump(2) << "\n";

  std::printf("\ncampaign %s on %s: %zu seed(s) in %.1f s (%d job(s)): %s\n",
              file.campaign.name.c_str(), scenario.name.c_str(), seeds.size(), elapsed, jobs,
              failing_runs.empty() ? "every invariant held"
                                   : (std::to_string(failing_runs.size()) + " failing").c_str());
  std::string faults;
  for (const auto& [name, n] : applied) faults += " " + name + " " + std::to_string(n);
  std::printf("  faults applied:%s\n", faults.empty() ? " none" : faults.c_str());
  std::printf(
      "  completed: %d of %zu runs (%d with the search ended short: no searcher left able); "
      "runs with two reports of one survivor: %d\n",
      completed, seeds.size(), short_of_area, duplicates);
  std::string verdicts;
  for (const auto& [name, n] : outcomes) verdicts += " " + name + " " + std::to_string(n);
  std::printf("  outcomes:%s\n", verdicts.c_str());
  std::printf("  search complete (mission s): %s\n", StatsLine(Stats(search), "s").c_str());
  std::printf("  min separation: %s\n", StatsLine(Stats(separation), "m").c_str());
  std::printf("  survivors rescued per run: %s\n", StatsLine(Stats(rescued), "").c_str());
  std::printf("  invariants violated:");
  for (const auto& [name, n] : by_invariant) std::printf(" %s %d", name.c_str(), n);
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
  if (o.verbose) {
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
      auto list = [](const std::vector<double>& v) {
        std::string out;
        for (double x : v) out += (out.empty() ? "" : " ") + std::to_string(x).substr(0, 5);
        return out.empty() ? std::string("-") : out;
      };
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
  if (!failing_runs.empty()) {
    std::printf("\nfailing seeds (each line replays one exactly):\n");
    for (const auto& f : failing_runs) {
      std::printf("  %s    # %s\n", f["replay"].get<std::string>().c_str(),
                  f["violations"][0]["invariant"].get<std::string>().c_str());
    }
  }
  std::printf("verdict: %s/verdict.json\n", out_dir.c_str());
  return failing_runs.empty() ? app::kExitOk : kExitViolation;
}

}  // namespace swarm::faults
