// Thesis chapter 5 reproduced: one searcher (thesis airframe, OBS controller, full physics)
// flies each IAMSAR pattern with its camera, over the flat area, around a 100 m mountain and
// over the hybrid area with ten survivors.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <sstream>

#include "repro.hpp"
#include "swarm/app/svg.hpp"
#include "swarm/control/controller.hpp"
#include "swarm/control/trajectory.hpp"
#include "swarm/physics/quadrotor.hpp"
#include "swarm/planning/coverage.hpp"
#include "swarm/planning/patterns.hpp"
#include "swarm/planning/sensor.hpp"

namespace swarm::repro {
namespace {

namespace pl = planning;

constexpr double kHeight = 100.0;  // search height above ground (thesis 5.4)
const pl::CameraParams kCamera;    // 60 degrees: W = 115 m at 100 m

struct Search {
  std::string id, title, thesis;
  physics::Terrain terrain;
  std::vector<Eigen::Vector3d> waypoints;  // after take-off, flight order
  Eigen::Vector2d start;
  std::vector<Eigen::Vector2d> survivors;
};

struct Result {
  double time_s = 0, battery_pct = 0, coverage_pct = 0, iae_m_s = 0, all_found_s = -1;
  int found = 0, false_alarms = 0;
  bool landed_early = false, crashed = false;
  std::vector<double> x, y;
  std::vector<double> gap_x, gap_y;  // centres of cells never swept (every other cell)
  std::set<int> found_set;
};

// Constant altitude per leg, high enough over the terrain along it.
std::vector<Eigen::Vector3d> Lift(const pl::Path& path, const physics::Terrain& t) {
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i + 1 < path.size(); i += 1) {
    double top = 0.0;
    for (int k = 0; k <= 50; ++k)
      top = std::max(top, t.Height(path[i] + (path[i + 1] - path[i]) * (k / 50.0)));
    if (out.empty()) out.emplace_back(path[i].x(), path[i].y(), top + kHeight);
    out.back().z() = std::max(out.back().z(), top + kHeight);
    out.emplace_back(path[i + 1].x(), path[i + 1].y(), top + kHeight);
  }
  return out;
}

Result Fly(const Search& s, const physics::Airframe& a) {
  Result r;
  physics::Quadrotor q(a, &s.terrain, physics::QuadrotorOptions{});
  q.Reset(Eigen::Vector3d(s.start.x(), s.start.y(), 0.0), 0.0);
  std::vector<Eigen::Vector3d> wps = {q.state().body.p_W};
  wps.push_back(wps.front() + Eigen::Vector3d(0, 0, s.waypoints.front().z() - wps.front().z()));
  for (const auto& w : s.waypoints) {
    if ((w - wps.back()).norm() > 1e-3) wps.push_back(w);
  }
  control::PolynomialTrajectory traj;
  std::string error;
  control::PolynomialTrajectory::StopAtWaypoints(wps, {10.0, 2.0}, 50.0, 0.0, &traj, &error);
  control::FlightController c(a, control::ControllerParams{});
  // Hover current, for the landing reserve.
  physics::Quadrotor probe(a, nullptr, physics::QuadrotorOptions{});
  probe.TrimHover();
  const double hover_current_a =
      physics::kRotors * probe.HoverDuty() * probe.state().motors[0].current_a +
      a.avionics_current_a;
  const pl::Polygon area = pl::Rectangle({0, 0}, {1000, 1000});
  pl::CoverageGrid grid(area, 10.0);
  std::mt19937_64 rng(11);
  const double dt = q.options().dt_s;
  const physics::ActiveFaults none;
  double landing_at = -1.0;
  const int max_steps = static_cast<int>((traj.duration_s() + 60.0) / dt);
  for (int k = 0; k < max_steps; ++k) {
    const auto& st = q.state();
    const double t = st.time_s;
    const double v = physics::PackVoltage(a.battery, st.battery, st.battery.current_a);
    // Land while 30 % of the pack (the knee of the discharge curve, where algorithm 2.1 turns
    // cubic) plus the descent itself are left: the descent at 0.7 m/s draws hover current.
    const double agl = st.body.p_W.z() - s.terrain.Height(st.body.p_W.head<2>());
    const double descent_dic = agl / 0.7 * hover_current_a / 3600.0 / a.battery.capacity_ah;
    if (landing_at < 0.0 && t > 10.0 &&
        (st.battery.Dic(a.battery) >= 0.7 - descent_dic ||
         physics::VoltageForSpeed(a.motor, a.k_drag_nm_s2, a.HoverRotorSpeed()) / v > 0.9)) {
      landing_at = t;
    }
    const control::FlatOutput sp = landing_at >= 0.0 ? control::EmergencyLandingSetpoint(
                                                           st.body.p_W.head<2>(), st.body, 0.7, 0.0)
                                                     : traj.Evaluate(t);
    if (k % 5 == 0) c.Update(st.body, sp, v, 5 * dt);
    q.StepPwm(c.output().pwm_us, Eigen::Vector3d::Zero(), none);
    const auto& n = q.state();
    if (landing_at < 0.0) r.iae_m_s += (n.body.p_W - sp.p_W).norm() * dt;
    if (k % 500 == 0 && landing_at < 0.0 && t > traj.segment_times()[0]) {
      // A look every 0.5 s once up at search height.
      const double look_agl = n.body.p_W.z() - s.terrain.Height(n.body.p_W.head<2>());
      const pl::Polygon fp = pl::Footprint(kCamera, n.body.p_W, n.body.q_WB, s.terrain);
      const pl::DetectionRates rates = pl::RatesAtHeight(look_agl);
      grid.RecordLook(fp, 1.0 - rates.beta);
      for (const auto& o : pl::Look(fp, s.survivors, rates, 1.0, &rng)) {
        if (!o.true_survivor) {
          ++r.false_alarms;
        } else if (r.found_set.insert(o.survivor_index).second &&
                   r.found_set.size() == s.survivors.size()) {
          r.all_found_s = t;
        }
      }
      r.x.push_back(n.body.p_W.x());
      r.y.push_back(n.body.p_W.y());
    }
    if (n.crashed) {
      r.crashed = true;
      break;
    }
    if ((landing_at >= 0.0 || t > traj.duration_s()) && n.landed && t > 20.0) break;
    if (landing_at < 0.0 && t > traj.duration_s() + 1.0) break;  // pattern flown
  }
  r.time_s = q.state().time_s;
  r.landed_early = landing_at >= 0.0;
  r.battery_pct = 100.0 * q.state().battery.Dic(a.battery);
  r.coverage_pct = 100.0 * grid.CoveredFraction();
  for (int cell : grid.UncoveredCells()) {
    if ((cell % grid.cols()) % 2 || (cell / grid.cols()) % 2) continue;
    r.gap_x.push_back(grid.CellCenter(cell).x());
    r.gap_y.push_back(grid.CellCenter(cell).y());
  }
  r.found = static_cast<int>(r.found_set.size());
  return r;
}

void Picture(const std::string& dir,
             const Search& s,
             const Result& r,
             const std::string& airframe) {
  app::SvgChart chart(s.title + " (" + airframe +
                          "): " + std::to_string(static_cast<int>(r.coverage_pct)) +
                          " % covered, " + std::to_string(r.found) + " found",
                      "x (m)", "y (m)");
  for (const auto& p : s.terrain.peaks()) {
    std::vector<double> px, py;
    for (int k = 0; k <= 64; ++k) {
      const double ang = 2 * M_PI * k / 64;
      px.push_back(p.center_W.x() + p.width_x_m * std::cos(ang));
      py.push_back(p.center_W.y() + p.width_y_m * std::sin(ang));
    }
    // Each mountain's 1/e contour; one legend entry for all.
    chart.AddSeries(&p == &s.terrain.peaks().front() ? "mountain" : "", px, py, "#8c564b");
  }
  if (!r.gap_x.empty()) chart.AddSeries("not covered", r.gap_x, r.gap_y, "#ffbb78", true);
  chart.AddSeries("track", r.x, r.y, "#1f77b4");
  std::vector<double> fx, fy, mx, my;
  for (size_t i = 0; i < s.survivors.size(); ++i) {
    auto& xs = r.found_set.count(static_cast<int>(i)) ? fx : mx;
    auto& ys = r.found_set.count(static_cast<int>(i)) ? fy : my;
    xs.push_back(s.survivors[i].x());
    ys.push_back(s.survivors[i].y());
  }
  if (!fx.empty()) chart.AddSeries("survivor found", fx, fy, "#2ca02c", true);
  if (!mx.empty()) chart.AddSeries("survivor missed", mx, my, "#d62728", true);
  chart.SetEqualAxes(true);
  chart.Write(dir + "/ch5_" + s.id + "_" + airframe + ".svg");
}

std::vector<Search> Searches() {
  const pl::Polygon area = pl::Rectangle({0, 0}, {1000, 1000});
  const double S = kCamera.SweepWidth(kHeight);  // C = 1
  const physics::Terrain flat;
  const physics::TerrainPeak mountain{{500, 500}, 100, 150, 150};
  const physics::Terrain hybrid({{{300, 700}, 100, 120, 120}, {{700, 300}, 100, 120, 120}});
  const std::vector<Eigen::Vector2d> survivors = {{120, 180}, {170, 230}, {420, 860}, {470, 900},
                                                  {820, 780}, {610, 520}, {880, 150}, {920, 210},
                                                  {250, 560}, {660, 640}};
  std::vector<Search> out;
  auto add = [&](std::string id, std::string title, std::string thesis, const physics::Terrain& t,
                 const pl::Path& path, Eigen::Vector2d start, bool with_survivors) {
    Search s;
    s.id = std::move(id);
    s.title = std::move(title);
    s.thesis = std::move(thesis);
    s.terrain = t;
    s.waypoints = Lift(path, t);
    s.start = start;
    if (with_survivors) s.survivors = survivors;
    out.push_back(s);
  };
  add("flat_pt", "flat, parallel track", "20 min / 81.22 % / 100 % / IAE 0.1534", flat,
      pl::ParallelTrack(area, S, {950, 50}), {950, 50}, false);
  add("flat_cls", "flat, creeping line", "20 min / 80 % / 100 % / IAE 0.8161", flat,
      pl::CreepingLine(area, S, {50, 50}), {50, 50}, false);
  add("flat_esc", "flat, expanding square", "17 min / 76.31 % / 80 % / IAE 0.1584", flat,
      pl::ExpandingSquare(area, {500, 500}, S, 0.0), {500, 500}, false);
  {
    // Contour search around the mountain: a spiral at 100 m above its slopes.
    Search s;
    s.id = "contour";
    s.title = "contour search around a 100 m mountain";
    s.thesis = "6 min / 13.44 %";
    s.terrain = physics::Terrain({mountain});
    s.waypoints = pl::ContourSearch(area, s.terrain, mountain, kHeight, S, 0.5 * S, 300, 0.3);
    s.start = {500, 150};
    out.push_back(s);
  }
  add("hybrid_pt", "hybrid, parallel track", "all 10 in ~25 min", hybrid,
      pl::ParallelTrack(area, S, {950, 50}), {950, 50}, true);
  add("hybrid_cls", "hybrid, creeping line", "all 10 in ~25 min", hybrid,
      pl::CreepingLine(area, S, {50, 50}), {50, 50}, true);
  add("hybrid_esc", "hybrid, expanding square", "7 in < 20 min", hybrid,
      pl::ExpandingSquare(area, {500, 500}, S, 0.0), {500, 500}, true);
  return out;
}

}  // namespace

int RunCh5(const std::string& out_dir, const std::string& airframe_name, bool ideal_battery) {
  physics::Airframe a;
  if (!physics::AirframeByName(airframe_name, &a)) {
    std::fprintf(stderr, "ch5: --airframe: unknown airframe '%s'\n", airframe_name.c_str());
    return 2;
  }
  a.battery.ideal = ideal_battery;
  if (ideal_battery) a.name += "_ideal_battery";
  std::ostringstream md;
  md << "# Thesis chapter 5, reproduced\n\nOne searcher, airframe `" << a.name
     << "`, OBS controller at "
        "200 Hz, physics 1 kHz, camera 60 degrees at 100 m above ground (sweep width W = "
     << kCamera.SweepWidth(kHeight)
     << " m, spacing S = W), Table 5.1 sensor, a look every "
        "0.5 s, speed <= 10 m/s. Battery: % of capacity drawn; the searcher lands where it is "
        "with 30 % of the pack left (the knee of the discharge curve).\n\n"
        "| search | time | battery % | covered % | survivors found | IAE m s | thesis |\n"
        "|---|---|---|---|---|---|---|\n";
  std::printf("%-40s %8s %8s %8s %10s %9s  %s\n", "search", "time s", "batt %", "cover %", "found",
              "IAE m s", "thesis");
  for (const Search& s : Searches()) {
    const Result r = Fly(s, a);
    Picture(out_dir, s, r, a.name);
    char found[64];
    if (s.survivors.empty()) {
      std::snprintf(found, sizeof(found), "-");
    } else if (r.all_found_s >= 0) {
      std::snprintf(found, sizeof(found), "%d/%zu (all by %.0f s)", r.found, s.survivors.size(),
                    r.all_found_s);
    } else {
      std::snprintf(found, sizeof(found), "%d/%zu", r.found, s.survivors.size());
    }
    const std::string note = r.crashed ? " (crashed)" : r.landed_early ? " (battery)" : "";
    std::printf("%-40s %8.0f %8.1f %8.1f %10s %9.1f  %s%s\n", s.title.c_str(), r.time_s,
                r.battery_pct, r.coverage_pct, found, r.iae_m_s, s.thesis.c_str(), note.c_str());
    std::fflush(stdout);
    md << "| " << s.title << note << " | " << static_cast<int>(r.time_s) << " s | " << r.battery_pct
       << " | " << r.coverage_pct << " | " << found << " | " << r.iae_m_s << " | " << s.thesis
       << " |\n";
  }
  md << "\n";
  for (const Search& s : Searches()) md << "![](ch5_" << s.id << "_" << a.name << ".svg)\n";
  std::ofstream(out_dir + "/ch5_" + a.name + ".md") << md.str();
  std::printf("wrote %s/ch5_%s.md and its pictures\n", out_dir.c_str(), a.name.c_str());
  return 0;
}

}  // namespace swarm::repro
