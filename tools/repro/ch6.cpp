// Chapter 6: search with a swarm. Squadron (centralised, decentralised) and distributed
// search with 2, 5 and 10 searchers, distributed search with agent 2 failing at Y = 450 m, and
// the full case study with its rescue; every run is the deterministic mission simulation of
// the same brains the agent processes fly. Each case's search time over its lower bound has a
// ceiling, the ratio last measured: a run above it fails, so the search cannot silently slow
// (ctest runs it), and so has the case study's rescues' total time. A ceiling comes down when
// the mission speeds up, never up.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "repro.hpp"
#include "swarm/app/process.hpp"
#include "swarm/app/svg.hpp"
#include "swarm/planning/sensor.hpp"
#include "swarm/sim/mission_sim.hpp"

namespace swarm::repro {
namespace {

using nlohmann::json;

struct Case {
  std::string id, scenario, label;
  int searchers = 0;
  bool fail_agent_2 = false;
  double thesis_s = 0.0;     // 0: no thesis figure
  bool distributed = false;  // fly the scenario as distributed search, whatever it says
  double ceiling = 0.0;      // search time / lower bound, at most
  double target = 0.0;       // the ratio the search is meant to reach (0: none set)
};

// The ratchet: the ratio each case flew at when last measured (rounded up, and 0.01 more for
// the last digit of a float), and the targets of the search's own speed.
struct Ratchet {
  double ceiling, target;
};
Ratchet RatchetOf(const std::string& id) {
  static const std::map<std::string, Ratchet> kRatchet = {
      {"squadron_centralised_2", {1.49, 1.20}},
      {"squadron_decentralised_2", {1.39, 1.20}},
      {"distributed_2", {1.20, 1.08}},
      {"squadron_centralised_5", {1.70, 1.20}},
      {"squadron_decentralised_5", {1.57, 1.20}},
      {"distributed_5", {1.25, 1.08}},
      {"squadron_centralised_10", {1.55, 1.20}},
      {"squadron_decentralised_10", {1.33, 1.20}},
      {"distributed_10", {1.40, 1.08}},
      {"distributed_5_agent2_fails", {1.75, 0.0}},
      {"distributed_10_agent2_fails", {1.74, 0.0}},
      {"case_study", {1.77, 1.30}},
      {"case_study_distributed", {1.36, 1.08}},
  };
  return kRatchet.at(id);
}

struct Result {
  bool complete = false;
  double search_s = -1.0, all_found_s = -1.0, end_s = 0.0, wall_s = 0.0, bound_s = 0.0;
  int found = 0, rescued = 0, false_reports = 0, allocations = 0;
  double coverage = 0.0, min_sep_m = 0.0;
  std::vector<double> t, cov;                                     // coverage over time
  std::map<std::uint32_t, std::vector<double>> track_x, track_y;  // each searcher's, searching
  std::vector<std::pair<std::uint32_t, double>> rescue_s;         // rescuer, dispatch to arrival
  std::string failed_at;
};

// Where each searcher is, until the search is complete.
void SampleTracks(const mission::Scenario& sc, const sim::MissionSim& sim, Result* r) {
  if (sim.tracker().search_complete_s()) return;
  for (const auto& a : sc.agents) {
    if (a.role != types::Role::kSearch) continue;
    const auto& p = sim.agent(a.id).vehicle().quadrotor().state().body.p_W;
    r->track_x[a.id].push_back(p.x());
    r->track_y[a.id].push_back(p.y());
  }
}

// The searchers' flights over the area until the search was complete, one colour each.
void TrackPicture(const std::string& path,
                  const std::string& title,
                  const mission::Scenario& sc,
                  const Result& r) {
  app::SvgChart chart(title, "x (m)", "y (m)");
  const auto [lo, hi] = sc.AreaBounds();
  chart.AddSeries("area", {lo.x(), hi.x(), hi.x(), lo.x(), lo.x()},
                  {lo.y(), lo.y(), hi.y(), hi.y(), lo.y()}, "#000000");
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
  size_t k = 0;
  for (const auto& [id, xs] : r.track_x) {
    chart.AddSeries("searcher " + std::to_string(id), xs, r.track_y.at(id), colors[k++ % 6]);
  }
  std::vector<double> mx, my;
  for (const auto& m : sc.meeting_points_W) {
    mx.push_back(m.x());
    my.push_back(m.y());
  }
  if (!mx.empty()) chart.AddSeries("meeting point", mx, my, "#000000", true);
  chart.SetEqualAxes(true);
  chart.Write(path, 640, 640);
}

Result Fly(const Case& c, const std::string& root) {
  mission::Scenario sc = mission::LoadScenarioFile(root + "/" + c.scenario);
  if (c.distributed) sc.strategy = mission::Strategy::kDistributed;
  sim::MissionSim sim(sc, {}, 1);
  Result r;
  r.bound_s = brain::SearchLowerBoundS(sc);
  const double wall0 = app::MonotonicNowS();
  double next_sample = 0.0;
  std::map<std::uint32_t, double> dispatched, arrived;
  bool failed = false;
  while (sim.mission_time() < sc.max_duration_s + 600.0) {
    sim.Step();
    const double t = sim.mission_time();
    if (c.fail_agent_2 && !failed) {
      const auto& p = sim.agent(2).vehicle().quadrotor().state().body.p_W;
      if (p.y() >= 450.0 && sim.agent(2).brain().mode() == types::Mode::kSearch) {
        sim.Fail(2, "motor failure at Y = 450 m");
        failed = true;
        char b[96];
        std::snprintf(b, sizeof(b), "t = %.1f s at (%.0f, %.0f)", t, p.x(), p.y());
        r.failed_at = b;
      }
    }
    if (t >= next_sample) {
      r.t.push_back(t);
      r.cov.push_back(100.0 * sim.tracker().coverage());
      next_sample += 2.0;
      SampleTracks(sc, sim, &r);
    }
    for (const auto& [id, task] : sim.tracker().tasks()) {
      dispatched.emplace(id, task.mission_time_s);  // first heard of: its dispatch
      if (task.status == types::RescueStatus::kArrived) arrived.emplace(id, task.mission_time_s);
    }
    if (sim.tracker().MissionComplete()) {
      r.complete = true;
      break;
    }
  }
  const auto& tr = sim.tracker();
  r.wall_s = app::MonotonicNowS() - wall0;
  r.end_s = sim.mission_time();
  r.search_s = tr.search_complete_s().value_or(-1.0);
  const auto times = tr.FindTimes();
  if (times.size() == sc.survivors.size() && !times.empty()) r.all_found_s = times.back();
  r.found = tr.TrueSurvivorsFound();
  r.rescued = tr.TrueSurvivorsRescued();
  r.false_reports = tr.FalseReports();
  r.allocations = static_cast<int>(sim.allocations().size());
  r.coverage = tr.coverage();
  r.min_sep_m = sim.min_separation_m();
  // Rescue time: dispatch (the leader's word) to arrival over the collection.
  for (const auto& [id, t] : arrived) {
    if (dispatched.count(id))
      r.rescue_s.emplace_back(tr.tasks().at(id).rescuer_id, t - dispatched.at(id));
  }
  std::sort(r.rescue_s.begin(), r.rescue_s.end());
  return r;
}

std::string F(double v, int digits = 0) {
  if (v < 0.0) return "–";
  char b[32];
  std::snprintf(b, sizeof(b), "%.*f", digits, v);
  return b;
}

// The chapter's cases, each with its ratchet.
std::vector<Case> Cases() {
  const std::map<int, double> thesis = {{2, 817.0}, {5, 330.0}, {10, 165.0}};
  std::vector<Case> cases;
  for (int n : {2, 5, 10}) {
    for (const char* st : {"squadron_centralised", "squadron_decentralised", "distributed"}) {
      const std::string name = std::string(st) + "_" + std::to_string(n);
      cases.push_back({name, "ch6/" + name + ".yaml", st, n, false, thesis.at(n)});
    }
  }
  for (int n : {5, 10}) {
    cases.push_back({"distributed_" + std::to_string(n) + "_agent2_fails",
                     "ch6/distributed_" + std::to_string(n) + ".yaml",
                     "distributed, agent 2 fails at Y = 450 m", n, true, 0.0});
  }
  cases.push_back({"case_study", "case_study.yaml",
                   "full case study, hybrid (5 searchers, 6 rescuers)", 5, false, 0.0});
  cases.push_back({"case_study_distributed", "case_study.yaml",
                   "the case study flown as distributed search", 5, false, 0.0, true});

  for (auto& c : cases) {
    const Ratchet r = RatchetOf(c.id);
    c.ceiling = r.ceiling;
    c.target = r.target;
  }
  return cases;
}

// The document's head and the table's.
void WriteHeader(std::ostringstream* out) {
  std::ostringstream& md = *out;
  md << "# Chapter 6 reproduced: search and rescue with a swarm\n\n"
     << "Every row is one run of the deterministic mission simulation (seed 1): the agents' "
        "brains, controllers and airframes as the agent processes fly them, over a simulated "
        "network. Search time: when the merged coverage reached 100 %. Lower bound: A/(N·W·v) "
        "plus the transit to the area and the climb to the search height (W = "
     << F(planning::CameraParams{}.SweepWidth(100.0), 1)
     << " m at 100 m, v = 10 m/s, 5 m/s climb). Thesis: fig. 6.11 (time to scan the area and "
        "find all 10 survivors). Ceiling: the ratio a run may not exceed (the last measured); "
        "target: the ratio the search is meant to reach.\n\n"
     << "| case | N | search time, s | all 10 found, s | lower bound, s | ratio | ceiling | "
        "target | thesis, s | coverage | found | false | allocations issued | min separation, m "
        "| wall, s |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | "
        "--- |\n";
}

// A case's row of the table and its JSON record.
void WriteRow(
    const Case& c, const Result& r, double ratio, std::ostringstream* out, json* records) {
  std::ostringstream& md = *out;
  md << "| " << c.label << (c.fail_agent_2 ? " (" + r.failed_at + ")" : "") << " | " << c.searchers
     << " | " << F(r.search_s, 1) << " | " << F(r.all_found_s, 1) << " | " << F(r.bound_s, 1)
     << " | " << F(ratio, 2) << " | " << F(c.ceiling, 2) << " | "
     << (c.target > 0 ? F(c.target, 2) : "–") << " | " << (c.thesis_s > 0 ? F(c.thesis_s) : "–")
     << " | " << F(100.0 * r.coverage, 1) << " % | " << r.found << " | " << r.false_reports << " | "
     << r.allocations << " | " << F(r.min_sep_m, 1) << " | " << F(r.wall_s, 1) << " |\n";
  records->push_back({{"case", c.id},
                      {"searchers", c.searchers},
                      {"complete", r.complete},
                      {"search_time_s", r.search_s},
                      {"all_found_s", r.all_found_s},
                      {"lower_bound_s", r.bound_s},
                      {"ratio_ceiling", c.ceiling},
                      {"ratio_target", c.target},
                      {"thesis_s", c.thesis_s},
                      {"coverage", r.coverage},
                      {"survivors_found", r.found},
                      {"survivors_rescued", r.rescued},
                      {"false_reports", r.false_reports},
                      {"reallocations", r.allocations},
                      {"min_separation_m", r.min_sep_m},
                      {"mission_end_s", r.end_s},
                      {"wall_s", r.wall_s}});
}

// The case study's rescue beside Table 6.1, and whether its rescues together took no longer
// than the ceiling (their sum last measured: it comes down, never up).
bool WriteRescue(const Result& study, std::ostringstream* md) {
  constexpr double kRescueCeilingS = 512.0;
  *md << "\n## Case study rescue (thesis Table 6.1)\n\n"
      << "| rescuer | rescue time (dispatch to arrival), s | thesis Table 6.1 (R1-R6), s |\n"
      << "| --- | --- | --- |\n";
  const std::vector<double> table61 = {100, 70, 100, 140, 60, 90};
  double total = 0.0;
  for (size_t i = 0; i < study.rescue_s.size(); ++i) {
    *md << "| agent " << study.rescue_s[i].first << " (R" << i + 1 << ") | "
        << F(study.rescue_s[i].second, 1) << " | " << (i < table61.size() ? F(table61[i]) : "–")
        << " |\n";
    total += study.rescue_s[i].second;
  }
  const bool ok = study.rescue_s.size() == table61.size() && total <= kRescueCeilingS;
  *md << "\nCase study: search " << F(study.search_s, 1) << " s, all survivors found at "
      << F(study.all_found_s, 1) << " s, " << study.rescued << " of 10 rescued, mission over at "
      << F(study.end_s, 1) << " s, rescues " << F(total, 1) << " s together (ceiling "
      << F(kRescueCeilingS, 0) << " s, thesis 560 s), flown as the thesis' hybrid plan "
      << "(expanding squares and contour search from meeting points).\n";
  std::cout << "ch6: the case study's " << study.rescue_s.size() << " rescues " << F(total, 1)
            << " s together" << (ok ? "" : ", ABOVE the ceiling " + F(kRescueCeilingS, 0) + " s")
            << std::endl;
  return ok;
}

}  // namespace

// Over 60 lines: the chapter's table, plots and JSON written in the order the document reads;
// every figure comes from Fly.
int RunCh6(const std::string& out_dir) {
  const std::string root = std::string(SWARM_SOURCE_DIR) + "/tools/scenarios";
  const std::vector<Case> cases = Cases();
  std::ostringstream md;
  WriteHeader(&md);
  json out = json::array();
  std::map<int, std::vector<std::pair<std::string, Result>>> by_n;
  Result study;
  std::map<std::string, Result> flights;  // the case study's, for their pictures
  int failures = 0;
  for (const auto& c : cases) {
    std::cout << "ch6: " << c.id << " ..." << std::flush;
    const Result r = Fly(c, root);
    const double ratio = r.search_s > 0 ? r.search_s / r.bound_s : -1.0;
    const bool slower = !(ratio > 0.0 && ratio <= c.ceiling);
    std::cout << " search " << F(r.search_s, 1) << " s, "
              << (r.complete ? "complete" : "NOT complete") << ", " << F(ratio, 3) << " x the bound"
              << (slower ? " ABOVE its ceiling " + F(c.ceiling, 2) : "") << " (" << F(r.wall_s, 1)
              << " s wall)" << std::endl;
    failures += r.complete && !slower ? 0 : 1;
    WriteRow(c, r, ratio, &md, &out);
    if (!c.fail_agent_2 && c.id.rfind("case_study", 0) != 0) {
      by_n[c.searchers].push_back({c.label, r});
    }
    if (c.fail_agent_2) by_n[-c.searchers].push_back({c.label, r});
    if (c.id == "case_study") study = r;
    if (c.id.rfind("case_study", 0) == 0) flights[c.id] = r;
  }
  failures += WriteRescue(study, &md) ? 0 : 1;
  // Coverage over time, one chart per swarm size.
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"};
  md << "\n## Coverage over time\n\n";
  for (const auto& [n, rows] : by_n) {
    app::SvgChart chart(n > 0 ? std::to_string(n) + " searchers"
                              : std::to_string(-n) + " searchers, agent 2 fails at Y = 450 m",
                        "mission time, s", "coverage, %");
    size_t k = 0;
    for (const auto& [label, r] : rows) chart.AddSeries(label, r.t, r.cov, colors[k++ % 4]);
    const std::string file =
        "ch6_coverage_" + (n > 0 ? std::to_string(n) : "fail_" + std::to_string(-n)) + ".svg";
    chart.Write(out_dir + "/" + file);
    md << "![" << file << "](" << file << ")\n\n";
  }
  // The case study's search flights, hybrid and distributed.
  md << "## The case study's search flights\n\n";
  const mission::Scenario study_sc = mission::LoadScenarioFile(root + "/case_study.yaml");
  for (const char* id : {"case_study", "case_study_distributed"}) {
    const std::string file = std::string("ch6_") + id + "_tracks.svg";
    const Result& r = flights.at(id);
    TrackPicture(out_dir + "/" + file,
                 std::string(id) + ": search complete at " + F(r.search_s, 1) + " s", study_sc, r);
    md << "![" << file << "](" << file << ")\n\n";
  }
  std::ofstream(out_dir + "/ch6.md") << md.str();
  std::ofstream(out_dir + "/ch6.json") << out.dump(2) << "\n";
  std::cout << md.str() << "\nch6: wrote " << out_dir << "/ch6.md, ch6.json and plots\n";
  return failures == 0 ? app::kExitOk : app::kExitFailure;
}

}  // namespace swarm::repro
