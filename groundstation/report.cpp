// The mission report.
#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "swarm/app/json.hpp"
#include "swarm/app/svg.hpp"
#include "swarm/brain/brain.hpp"
#include "swarm/ledger/verdict.hpp"
#include "swarm/physics/terrain.hpp"
#include "swarm/planning/geometry.hpp"
#include "swarm/planning/sensor.hpp"

namespace swarm::gs {
namespace {

using nlohmann::json;

// Thesis figures: search time of distributed search by searcher count (fig. 6.11) and the
// rescue times of R1-R6 in the case study (Table 6.1).
const std::map<int, double> kThesisSearchS = {{2, 817.0}, {5, 330.0}, {10, 165.0}};
const std::vector<double> kThesisRescueS = {100.0, 70.0, 100.0, 140.0, 60.0, 90.0};
const double kCruiseSpeed = brain::BrainParams{}.cruise_speed_m_s;

std::string Fmt(double v, int digits = 1) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", digits, v);
  return b;
}

const char* Color(std::size_t i) {
  static const char* kColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                  "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
                                  "#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173"};
  return kColors[i % (sizeof(kColors) / sizeof(kColors[0]))];
}

const char* ModeColor(const std::string& mode) {
  if (mode == "idle" || mode == "landed") return "#d9d9d9";
  if (mode == "takeoff" || mode == "landing") return "#9ecae1";
  if (mode == "transit") return "#6baed6";
  if (mode == "search") return "#31a354";
  if (mode == "rescue") return "#fd8d3c";
  if (mode == "return_to_base") return "#756bb1";
  if (mode == "failed") return "#de2d26";
  return "#bdbdbd";
}

struct Sample {
  double t, x, y, z, soc;
  std::string mode;
};

struct LogData {
  std::map<int, std::vector<Sample>> states;
  std::vector<json> events;
  std::map<std::uint32_t, std::map<std::string, double>> task_times;  // task -> status -> t
  std::map<std::uint32_t, json> tasks;
};

LogData ReadLog(const std::string& path) {
  LogData d;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    json rec = json::parse(line, nullptr, false);
    if (rec.is_discarded() || rec.value("kind", "") != "sample") continue;
    const std::string topic = rec.value("topic", "");
    const json& s = rec["sample"];
    if (topic == "swarm/state") {
      const auto& p = s["pos_enu_m"];
      if (!p.is_array() || p.size() != 3 || !s["mission_time_s"].is_number()) continue;
      d.states[s["agent_id"].get<int>()].push_back(
          {s["mission_time_s"].get<double>(), p[0].get<double>(), p[1].get<double>(),
           p[2].get<double>(), s["battery_soc"].is_number() ? s["battery_soc"].get<double>() : 0.0,
           s.value("mode", "")});
    } else if (topic == "swarm/event") {
      d.events.push_back(s);
    } else if (topic == "swarm/rescue") {
      const auto id = s["task_id"].get<std::uint32_t>();
      auto& times = d.task_times[id];
      const std::string status = s.value("status", "");
      const double t = s["mission_time_s"].get<double>();
      if (!times.count(status) || t < times[status]) times[status] = t;
      d.tasks[id] = s;
    }
  }
  for (auto& [id, v] : d.states) {
    std::sort(v.begin(), v.end(), [](const Sample& a, const Sample& b) { return a.t < b.t; });
  }
  std::sort(d.events.begin(), d.events.end(), [](const json& a, const json& b) {
    return a["mission_time_s"].get<double>() < b["mission_time_s"].get<double>();
  });
  return d;
}

int Searchers(const mission::Scenario& s) {
  return static_cast<int>(std::count_if(s.agents.begin(), s.agents.end(), [](const auto& a) {
    return a.role == types::Role::kSearch;
  }));
}

// --- The map -----------------------------------------------------------------------------------

// Over 80 lines: one SVG drawn layer by layer (terrain, area, tracks, reports, legend), each
// layer a few lines over the same projection; split, the layers would each need all of it.
std::string MapSvg(const mission::Scenario& sc,
                   const ledger::MissionTracker& tr,
                   const LogData& d) {
  const auto [alo, ahi] = sc.AreaBounds();
  Eigen::Vector2d lo = alo, hi = ahi;
  for (const auto& a : sc.agents) {
    lo = lo.cwiseMin(a.start_W.head<2>());
    hi = hi.cwiseMax(a.start_W.head<2>());
  }
  lo = lo.cwiseMin(sc.base_W);
  hi = hi.cwiseMax(sc.base_W);
  const double margin = 0.05 * (hi - lo).maxCoeff();
  lo -= Eigen::Vector2d::Constant(margin);
  hi += Eigen::Vector2d::Constant(margin);
  const double size_px = 640.0;
  const double scale = size_px / (hi - lo).maxCoeff();
  const double w = (hi.x() - lo.x()) * scale, h = (hi.y() - lo.y()) * scale;
  auto X = [&](double x) { return Fmt((x - lo.x()) * scale, 1); };
  auto Y = [&](double y) { return Fmt(h - (y - lo.y()) * scale, 1); };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << Fmt(w, 0) << "' height='" << Fmt(h, 0)
    << "' style='background:#fbfbf8'>";
  // Terrain: shaded cells, darker with height.
  const physics::Terrain terrain(sc.terrain);
  const int n = 60;
  double top = 1e-9;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d p(lo.x() + (i + 0.5) * (hi.x() - lo.x()) / n,
                              lo.y() + (j + 0.5) * (hi.y() - lo.y()) / n);
      top = std::max(top, terrain.Height(p));
    }
  }
  if (top > 0.5) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double x0 = lo.x() + i * (hi.x() - lo.x()) / n;
        const double y0 = lo.y() + j * (hi.y() - lo.y()) / n;
        const double z =
            terrain.Height({x0 + 0.5 * (hi.x() - lo.x()) / n, y0 + 0.5 * (hi.y() - lo.y()) / n});
        if (z < 0.02 * top) continue;
        o << "<rect x='" << X(x0) << "' y='" << Y(y0 + (hi.y() - lo.y()) / n) << "' width='"
          << Fmt((hi.x() - lo.x()) / n * scale + 0.5) << "' height='"
          << Fmt((hi.y() - lo.y()) / n * scale + 0.5) << "' fill='#8c6d31' fill-opacity='"
          << Fmt(0.45 * z / top, 2) << "'/>";
      }
    }
  }
  // Cells never swept.
  const auto& g = tr.grid();
  for (int c : g.UncoveredCells()) {
    const Eigen::Vector2d p = g.CellCenter(c);
    o << "<rect x='" << X(p.x() - 0.5 * g.cell_m()) << "' y='" << Y(p.y() + 0.5 * g.cell_m())
      << "' width='" << Fmt(g.cell_m() * scale + 0.3) << "' height='"
      << Fmt(g.cell_m() * scale + 0.3) << "' fill='#de2d26' fill-opacity='0.6'/>";
  }
  // Area boundary.
  o << "<polygon fill='none' stroke='#333' stroke-width='1.5' points='";
  for (const auto& v : sc.area_W) o << X(v.x()) << "," << Y(v.y()) << " ";
  o << "'/>";
  // Collections.
  for (const auto& [id, t] : tr.tasks()) {
    o << "<circle cx='" << X(t.center_W.x()) << "' cy='" << Y(t.center_W.y()) << "' r='"
      << Fmt(std::max(t.radius_m, 8.0) * scale) << "' fill='#fd8d3c' fill-opacity='0.12' "
      << "stroke='#e6550d' stroke-dasharray='4 3'/>";
  }
  // Tracks.
  std::size_t k = 0;
  for (const auto& [id, v] : d.states) {
    o << "<polyline fill='none' stroke='" << Color(k++) << "' stroke-width='1.2' "
      << "stroke-opacity='0.85' points='";
    double last_t = -1e9;
    for (const auto& s : v) {
      if (s.t - last_t < 0.5) continue;
      last_t = s.t;
      o << X(s.x) << "," << Y(s.y) << " ";
    }
    o << "'><title>agent " << id << "</title></polyline>";
  }
  // Truth and reports.
  for (const auto& s : sc.survivors) {
    o << "<path d='M" << X(s.p_W.x() - 6 / scale) << " " << Y(s.p_W.y()) << " h" << Fmt(12.0)
      << " M" << X(s.p_W.x()) << " " << Y(s.p_W.y() + 6 / scale) << " v" << Fmt(12.0)
      << "' stroke='#000' stroke-width='1.5'/>";
  }
  for (const auto& [id, det] : tr.detections()) {
    bool real = false;
    for (const auto& s : sc.survivors) real = real || (det.p_W.head<2>() - s.p_W).norm() <= 15.0;
    o << "<circle cx='" << X(det.p_W.x()) << "' cy='" << Y(det.p_W.y()) << "' r='5' fill='"
      << (real ? "#31a354" : "#ff7f0e") << "' stroke='#000' stroke-width='0.5'><title>report "
      << std::hex << id << std::dec << " by agent " << det.reporter_id
      << " at t=" << Fmt(det.mission_time_s) << " s</title></circle>";
  }
  o << "<rect x='" << Fmt((sc.base_W.x() - lo.x()) * scale - 5) << "' y='"
    << Fmt(h - (sc.base_W.y() - lo.y()) * scale - 5)
    << "' width='10' height='10' fill='#000'><title>base</title></rect>";
  o << "</svg>";
  return o.str();
}

// --- Timeline ----------------------------------------------------------------------------------

std::string TimelineSvg(const mission::Scenario& sc,
                        const ledger::MissionTracker& tr,
                        const LogData& d,
                        double end_s) {
  const double left = 70, width = 820, row = 18;
  const double height = row * static_cast<double>(d.states.size() + 2) + 40;
  auto X = [&](double t) { return Fmt(left + width * std::clamp(t / end_s, 0.0, 1.0)); };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << Fmt(left + width + 20, 0)
    << "' height='" << Fmt(height, 0) << "' font-family='sans-serif' font-size='11'>";
  double y = 10;
  o << "<text x='4' y='" << Fmt(y + 12) << "'>reports</text>";
  for (const auto& [id, det] : tr.detections()) {
    o << "<line x1='" << X(det.mission_time_s) << "' x2='" << X(det.mission_time_s) << "' y1='"
      << Fmt(y) << "' y2='" << Fmt(y + row - 2) << "' stroke='#31a354' stroke-width='2'/>";
  }
  y += row;
  for (const auto& [id, v] : d.states) {
    const auto* spec = sc.FindAgent(static_cast<types::AgentId>(id));
    o << "<text x='4' y='" << Fmt(y + 12) << "'>" << id << " "
      << (spec && spec->role == types::Role::kRescue ? "rescue" : "search") << "</text>";
    for (size_t i = 0; i < v.size(); ++i) {
      const double t1 = i + 1 < v.size() ? v[i + 1].t : v[i].t;
      if (t1 <= v[i].t) continue;
      o << "<rect x='" << X(v[i].t) << "' y='" << Fmt(y) << "' width='"
        << Fmt(std::max(0.5, width * (t1 - v[i].t) / end_s)) << "' height='" << Fmt(row - 3)
        << "' fill='" << ModeColor(v[i].mode) << "'/>";
    }
    y += row;
  }
  for (const auto& [id, times] : d.task_times) {
    for (const auto& [status, t] : times) {
      if (status != "arrived") continue;
      o << "<circle cx='" << X(t) << "' cy='" << Fmt(y - row / 2) << "' r='3' fill='#e6550d'/>";
    }
  }
  // Axis.
  o << "<line x1='" << Fmt(left) << "' x2='" << Fmt(left + width) << "' y1='" << Fmt(y + 4)
    << "' y2='" << Fmt(y + 4) << "' stroke='#333'/>";
  const double step = end_s > 1200 ? 200 : end_s > 600 ? 100 : end_s > 200 ? 50 : 20;
  for (double t = 0; t <= end_s + 1e-9; t += step) {
    o << "<text x='" << X(t) << "' y='" << Fmt(y + 18) << "' text-anchor='middle'>" << Fmt(t, 0)
      << "</text>";
  }
  o << "<text x='" << Fmt(left + width / 2) << "' y='" << Fmt(y + 32)
    << "' text-anchor='middle'>mission time, s</text>";
  o << "</svg>";
  return o.str();
}

std::string Legend() {
  std::ostringstream o;
  o << "<p class='legend'>";
  for (const char* m :
       {"idle", "takeoff", "transit", "search", "rescue", "return_to_base", "landing", "failed"}) {
    o << "<span style='background:" << ModeColor(m) << "'>&nbsp;&nbsp;&nbsp;</span> " << m
      << " &nbsp; ";
  }
  o << "</p>";
  return o.str();
}

}  // namespace

json MissionJson(const mission::Scenario& sc, const ledger::MissionTracker& tr, double now_s) {
  json dets = json::array();
  for (const auto& [id, d] : tr.detections()) {
    dets.push_back({{"detection_id", id},
                    {"reporter_id", d.reporter_id},
                    {"relay_id", d.relay_id},
                    {"mission_time_s", d.mission_time_s},
                    {"pos_enu_m", {d.p_W.x(), d.p_W.y(), d.p_W.z()}},
                    {"confidence", d.confidence}});
  }
  json tasks = json::array();
  for (const auto& [id, t] : tr.tasks()) {
    tasks.push_back({{"task_id", id},
                     {"rescuer_id", t.rescuer_id},
                     {"status", types::ToString(t.status)},
                     {"mission_time_s", t.mission_time_s},
                     {"survivor_reports", t.detection_ids.size()}});
  }
  const auto times = tr.FindTimes();
  const json verdict = app::ToJson(ledger::Judge(sc, tr, {tr.MissionComplete(), now_s, true}));
  return {{"mission_time_s", now_s},
          {"outcome", verdict["outcome"]},
          {"complete", verdict["outcome"] == "complete"},
          {"ended", tr.MissionComplete()},
          {"reasons", verdict["reasons"]},
          {"completed_s", tr.completed_s() ? json(*tr.completed_s()) : json()},
          {"coverage", tr.coverage()},
          {"search_complete_s", tr.search_complete_s() ? json(*tr.search_complete_s()) : json()},
          {"search_ended_short_s", tr.search_ended_s() ? json(*tr.search_ended_s()) : json()},
          {"search_lower_bound_s", brain::SearchLowerBoundS(sc)},
          {"survivors", sc.survivors.size()},
          {"survivors_reported", tr.SurvivorsReported()},
          {"survivors_found", tr.TrueSurvivorsFound()},
          {"all_found_s",
           times.size() == sc.survivors.size() && !times.empty() ? json(times.back()) : json()},
          {"false_reports", tr.FalseReports()},
          {"survivors_rescued", tr.TrueSurvivorsRescued()},
          {"duplicate_reports_dropped", tr.duplicate_detections()},
          {"unrelayed_reports_ignored", tr.unrelayed_detections()},
          {"implausible_coverage_claims", tr.implausible_coverage_claims()},
          {"implausible_coverage_held", tr.implausible_coverage_held()},
          {"min_separation_m",
           std::isfinite(tr.min_separation_m()) ? json(tr.min_separation_m()) : json()},
          {"closest_pair", std::isfinite(tr.min_separation_m())
                               ? json{{"agents", {tr.closest_a(), tr.closest_b()}},
                                      {"mission_time_s", tr.closest_s()}}
                               : json()},
          {"agents_alive", tr.AgentsAlive()},
          {"leader", tr.leader()},
          {"term", tr.term()},
          {"detections", dets},
          {"rescue_tasks", tasks}};
}

namespace {

// The page's head and style, the mission's description and its verdict.
void WriteHeader(std::ostream& o,
                 const mission::Scenario& sc,
                 const ledger::MissionTracker& tr,
                 const json& summary,
                 double end_s) {
  o << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>swarmsar mission report: "
    << app::XmlEscape(sc.name) << "</title><style>"
    << "body{font-family:sans-serif;margin:24px;max-width:1000px;color:#222}"
    << "table{border-collapse:collapse;margin:8px 0 16px}td,th{border:1px solid #ccc;"
    << "padding:3px 8px;text-align:right}th{background:#f0f0f0}td.l,th.l{text-align:left}"
    << ".ok{color:#2ca02c;font-weight:bold}.bad{color:#d62728;font-weight:bold}"
    << ".legend span{display:inline-block;width:14px}</style></head><body>";
  o << "<h1>Mission report: " << app::XmlEscape(sc.name) << "</h1><p>"
    << app::XmlEscape(sc.description) << "<br>Scenario file <code>" << app::XmlEscape(sc.source)
    << "</code>, strategy " << mission::ToString(sc.strategy) << ", time scale "
    << Fmt(sc.time_scale, 0)
    << "×, ground station stop reason: " << app::XmlEscape(summary.value("reason", "?"))
    << ", wall time " << Fmt(summary.value("elapsed_s", 0.0)) << " s.</p>";
  const ledger::Verdict verdict = ledger::Judge(sc, tr, {tr.MissionComplete(), end_s, true});
  const bool complete = verdict.outcome == ledger::Outcome::kComplete;
  o << "<p>Outcome: <span class='" << (complete ? "ok'>" : "bad'>") << "mission "
    << ledger::ToString(verdict.outcome) << "</span>";
  if (tr.completed_s()) o << ", ended at mission time " << Fmt(*tr.completed_s()) << " s";
  o << ".</p>";
  if (!verdict.reasons.empty()) {
    o << "<ul>";
    for (const auto& r : verdict.reasons) {
      o << "<li><code>" << app::XmlEscape(r.code) << "</code>: " << app::XmlEscape(r.text)
        << "</li>";
    }
    o << "</ul>";
  }
}

// The headline table: search time against its bound and the thesis, coverage, reports,
// separation, rescues, the swarm at the end.
void WriteSearchTable(std::ostream& o,
                      const mission::Scenario& sc,
                      const ledger::MissionTracker& tr) {
  const int n = Searchers(sc);
  const double lb = brain::SearchLowerBoundS(sc);
  o << "<h2>Search</h2><table><tr><th class='l'>figure</th><th>this run</th><th>reference</th>"
    << "</tr>";
  o << "<tr><td class='l'>search time (100 % coverage), s</td><td>"
    << (tr.search_complete_s() ? Fmt(*tr.search_complete_s()) : std::string("not reached"))
    << "</td><td>lower bound max(A/(N·W·v) + transit to the area, D_far/v) + the climb to "
       "the search height = "
    << Fmt(lb) << " (N = " << n
    << ", W = " << Fmt(planning::CameraParams{}.SweepWidth(sc.search_height_m))
    << " m, v = " << Fmt(kCruiseSpeed, 0) << " m/s)";
  if (kThesisSearchS.count(n)) {
    o << "; thesis fig. 6.11, " << n << " agents: " << Fmt(kThesisSearchS.at(n), 0);
  }
  o << "</td></tr>";
  if (tr.search_complete_s()) {
    o << "<tr><td class='l'>search time / lower bound</td><td>"
      << Fmt(*tr.search_complete_s() / lb, 2) << "</td><td>target ≤ 1.10</td></tr>";
  }
  if (tr.search_ended_s()) {
    o << "<tr><td class='l'>search ended short, s</td><td>" << Fmt(*tr.search_ended_s())
      << "</td><td>every searcher gone or landed before the area was covered</td></tr>";
  }
  o << "<tr><td class='l'>coverage</td><td>" << Fmt(100.0 * tr.coverage()) << " %</td><td>100 %"
    << "</td></tr>";
  const auto times = tr.FindTimes();
  o << "<tr><td class='l'>survivors found</td><td>" << tr.TrueSurvivorsFound() << " / "
    << sc.survivors.size() << "</td><td>all</td></tr>";
  if (!times.empty()) {
    o << "<tr><td class='l'>last survivor found at, s</td><td>" << Fmt(times.back())
      << "</td><td></td></tr>";
  }
  o << "<tr><td class='l'>false reports</td><td>" << tr.FalseReports() << "</td><td>0</td></tr>";
  o << "<tr><td class='l'>duplicate reports dropped by the ground station</td><td>"
    << tr.duplicate_detections() << "</td><td></td></tr>";
  if (tr.implausible_coverage_held() > 0) {
    o << "<tr><td class='l bad'>cells claimed swept where no camera could have seen them, "
         "held back</td><td class='bad'>"
      << tr.implausible_coverage_held() << "</td><td>0</td></tr>";
  }
  if (std::isfinite(tr.min_separation_m())) {
    const bool close = tr.min_separation_m() < 5.0;
    o << "<tr><td class='l" << (close ? " bad" : "") << "'>closest two agents came (agents "
      << tr.closest_a() << " and " << tr.closest_b() << " at " << Fmt(tr.closest_s())
      << " s, from their states), m</td><td" << (close ? " class='bad'" : "") << ">"
      << Fmt(tr.min_separation_m()) << "</td><td>5</td></tr>";
  }
  o << "<tr><td class='l'>survivors rescued</td><td>" << tr.TrueSurvivorsRescued() << " / "
    << sc.survivors.size() << "</td><td></td></tr>";
  o << "<tr><td class='l'>agents alive at the end</td><td>" << tr.AgentsAlive() << " / "
    << sc.agents.size() << "</td><td></td></tr>";
  o << "<tr><td class='l'>leader, term</td><td>" << tr.leader() << ", " << tr.term()
    << "</td><td></td></tr></table>";
}

// The map of the tracks with its legend, and the timeline of modes.
void WriteMapAndTimeline(std::ostream& o,
                         const mission::Scenario& sc,
                         const ledger::MissionTracker& tr,
                         const LogData& d,
                         double end_s) {
  o << "<h2>Map</h2><p>Tracks over the terrain (brown: height), area boundary, base (black "
    << "square), survivors (black crosses), reports (green: a true survivor; orange: a false "
    << "report), collections (dashed orange circles), cells never swept (red).</p>"
    << MapSvg(sc, tr, d) << "<p class='legend'>";
  {
    std::size_t k = 0;
    for (const auto& [id, v] : d.states) {
      o << "<span style='background:" << Color(k++) << "'>&nbsp;&nbsp;&nbsp;</span> agent " << id
        << " &nbsp; ";
    }
  }
  o << "</p>";
  o << "<h2>Timeline</h2><p>Mode of each agent over mission time; green ticks: survivor "
    << "reports; orange dots: rescuers over their collection.</p>" << TimelineSvg(sc, tr, d, end_s)
    << Legend();
}

void WriteBattery(std::ostream& o, const LogData& d) {
  app::SvgChart battery("Battery", "mission time, s", "state of charge, %");
  std::size_t k = 0;
  for (const auto& [id, v] : d.states) {
    std::vector<double> x, y;
    double last = -1e9;
    for (const auto& s : v) {
      if (s.t - last < 1.0) continue;
      last = s.t;
      x.push_back(s.t);
      y.push_back(100.0 * s.soc);
    }
    battery.AddSeries("agent " + std::to_string(id), x, y, Color(k++));
  }
  o << "<h2>Battery</h2>" << battery.Render(760, 380);
}

// The rescue tasks, as thesis Table 6.1.
void WriteRescueTable(std::ostream& o,
                      const mission::Scenario& sc,
                      const ledger::MissionTracker& tr,
                      const LogData& d) {
  o << "<h2>Rescue</h2><table><tr><th>task</th><th>rescuer</th><th>survivor reports</th>"
    << "<th>dispatched, s</th><th>arrived, s</th><th>delivered, s</th><th>rescue time, s"
    << "</th><th>thesis Table 6.1, s</th></tr>";
  std::vector<types::AgentId> rescuers;
  for (const auto& a : sc.agents) {
    if (a.role == types::Role::kRescue) rescuers.push_back(a.id);
  }
  for (const auto& [id, t] : tr.tasks()) {
    const auto it = d.task_times.find(id);
    auto at = [&](const char* s) {
      if (it == d.task_times.end() || !it->second.count(s)) return std::string("–");
      return Fmt(it->second.at(s));
    };
    std::string rescue_time = "–";
    if (it != d.task_times.end() && it->second.count("dispatched") && it->second.count("arrived")) {
      rescue_time = Fmt(it->second.at("arrived") - it->second.at("dispatched"));
    }
    const auto r = std::find(rescuers.begin(), rescuers.end(), t.rescuer_id);
    const auto idx = static_cast<std::size_t>(r - rescuers.begin());
    o << "<tr><td>" << id << "</td><td>" << t.rescuer_id << " (R" << idx + 1 << ")</td><td>"
      << t.detection_ids.size() << "</td><td>" << at("dispatched") << "</td><td>" << at("arrived")
      << "</td><td>" << at("delivered") << "</td><td>" << rescue_time << "</td><td>"
      << (idx < kThesisRescueS.size() ? Fmt(kThesisRescueS[idx], 0) : std::string("–"))
      << "</td></tr>";
  }
  o << "</table><p>Rescue time: from dispatch to arrival over the collection (take-off, climb "
    << "to the flight level, transit, descent).</p>";
}

// The events (at most 300, without the routine landings and departures).
void WriteEvents(std::ostream& o, const LogData& d) {
  o << "<h2>Events</h2><table><tr><th>t, s</th><th>agent</th><th class='l'>severity</th>"
    << "<th class='l'>event</th></tr>";
  int shown = 0;
  for (const auto& e : d.events) {
    const std::string code = e.value("code", "");
    if (code == "landed" || code == "rescue_en_route") continue;
    if (++shown > 300) break;
    o << "<tr><td>" << Fmt(e["mission_time_s"].get<double>()) << "</td><td>"
      << e["source_id"].get<int>() << "</td><td class='l'>"
      << app::XmlEscape(e.value("severity", "")) << "</td><td class='l'>"
      << app::XmlEscape(e.value("text", "")) << "</td></tr>";
  }
  o << "</table>";
}

}  // namespace

bool WriteReport(const mission::Scenario& sc,
                 const ledger::MissionTracker& tr,
                 const std::string& run_log_path,
                 const json& summary,
                 const std::string& out_path,
                 std::string* error) {
  const LogData d = ReadLog(run_log_path);
  double end_s = 1.0;
  for (const auto& [id, v] : d.states) {
    if (!v.empty()) end_s = std::max(end_s, v.back().t);
  }
  std::ostringstream o;
  WriteHeader(o, sc, tr, summary, end_s);
  WriteSearchTable(o, sc, tr);
  WriteMapAndTimeline(o, sc, tr, d, end_s);
  WriteBattery(o, d);
  WriteRescueTable(o, sc, tr, d);
  WriteEvents(o, d);
  o << "<h2>Figures as JSON</h2><pre>" << app::XmlEscape(MissionJson(sc, tr, end_s).dump(1))
    << "</pre></body></html>\n";
  std::ofstream out(out_path);
  if (!out) {
    *error = out_path + ": cannot write";
    return false;
  }
  out << o.str();
  return static_cast<bool>(out);
}

}  // namespace swarm::gs
