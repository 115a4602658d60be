// Thesis chapter 3 reproduced: five scenarios flown by the LQR and the optimal backstepping
// controllers on the full physics of the thesis airframe, with a table beside the thesis'
// Table 3.3 and SVG plots of each flight.
#include "repro.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>

#include "swarm/app/svg.hpp"
#include "swarm/control/controller.hpp"
#include "swarm/control/path_optimizer.hpp"
#include "swarm/control/trajectory.hpp"
#include "swarm/physics/quadrotor.hpp"
#include "swarm/physics/wind.hpp"

namespace swarm::repro {
namespace {

using control::FlatOutput;

struct Trace {
  std::vector<double> t, x, y, z, xd, yd, zd, roll, pitch, yaw;
  std::array<std::vector<double>, 4> thrust;
};

struct Outcome {
  double iae_m_s = 0.0;
  double battery_pct = 0.0;
  double time_s = 0.0;
  double min_altitude_m = 1e9;
  double min_clearance_m = 1e9;
  bool crashed = false;
  bool landed = false;
  std::string note;
  Trace trace;
};

struct Scenario {
  std::string id, title;
  Eigen::Vector3d start;
  bool start_on_ground = false;
  double duration_s = 0.0;
  std::function<FlatOutput(double, const physics::QuadrotorState&)> setpoint;
  std::vector<physics::FaultWindow> faults;
  physics::WindParams wind;
  std::vector<control::Obstacle2D> obstacles;
  // Ends the flight early (e.g. landed after an emergency landing).
  std::function<bool(const physics::QuadrotorState&)> done;
  // Clears per-flight state (the scenario is flown once per controller).
  std::function<void()> reset;
  std::string thesis_lqr, thesis_obs;  // Table 3.3: IAE / battery % / time s
};

Eigen::Vector3d Euler(const Eigen::Quaterniond& q) {
  // ZYX (yaw, pitch, roll), for display only (thesis eq. 2.24 with the standard signs).
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  return {std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)),
          std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0)),
          std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))};
}

Outcome FlyScenario(const Scenario& sc,
                    const physics::Airframe& a,
                    control::ControlLaw law,
                    bool thesis_gains) {
  if (sc.reset) sc.reset();
  physics::Quadrotor q(a, nullptr, physics::QuadrotorOptions{});
  q.Reset(sc.start, 0.0);
  if (!sc.start_on_ground) q.TrimHover();
  control::ControllerParams params;
  params.law = law;
  params.lqr = thesis_gains ? control::ThesisLqrGains(a) : control::DesignLqr(a);
  if (thesis_gains) params.obs = control::ThesisObsGains();
  control::FlightController c(a, params);
  physics::WindModel wind(sc.wind, 7);
  Outcome o;
  const double dt = q.options().dt_s;
  const int every = 5;  // 200 Hz, as in the thesis
  const int steps = static_cast<int>(sc.duration_s / dt);
  for (int k = 0; k < steps; ++k) {
    const physics::QuadrotorState& s = q.state();
    const FlatOutput sp = sc.setpoint(s.time_s, s);
    if (k % every == 0) {
      c.Update(s.body, sp, physics::PackVoltage(a.battery, s.battery, s.battery.current_a),
               every * dt);
    }
    const Eigen::Vector3d w = wind.Step(s.time_s, dt, std::max(0.0, s.body.p_W.z()), s.body.v_W);
    q.StepPwm(c.output().pwm_us, w, physics::FaultsAt(sc.faults, s.time_s));
    const physics::QuadrotorState& n = q.state();
    o.iae_m_s += (n.body.p_W - sp.p_W).norm() * dt;
    if (n.time_s > 1.0) o.min_altitude_m = std::min(o.min_altitude_m, n.body.p_W.z());
    if (!sc.obstacles.empty()) {
      o.min_clearance_m =
          std::min(o.min_clearance_m, control::Clearance(sc.obstacles, n.body.p_W.head<2>()));
    }
    if (k % 50 == 0) {
      const Eigen::Vector3d e = Euler(n.body.q_WB);
      o.trace.t.push_back(n.time_s);
      o.trace.x.push_back(n.body.p_W.x());
      o.trace.y.push_back(n.body.p_W.y());
      o.trace.z.push_back(n.body.p_W.z());
      o.trace.xd.push_back(sp.p_W.x());
      o.trace.yd.push_back(sp.p_W.y());
      o.trace.zd.push_back(sp.p_W.z());
      o.trace.roll.push_back(e.x());
      o.trace.pitch.push_back(e.y());
      o.trace.yaw.push_back(e.z());
      for (int i = 0; i < 4; ++i) o.trace.thrust[i].push_back(n.rotor_thrust_n(i));
    }
    if (n.crashed) {
      o.crashed = true;
      break;
    }
    if (sc.done && sc.done(n)) break;
  }
  o.time_s = q.state().time_s;
  o.landed = q.state().landed && !o.crashed;
  o.battery_pct = 100.0 * q.state().battery.Dic(a.battery);
  return o;
}

void Plot(const std::string& dir,
          const std::string& stem,
          const Scenario& sc,
          const std::string& law,
          const Outcome& o) {
  const Trace& t = o.trace;
  app::SvgChart top(sc.title + " (" + law + "): track, top view", "x (m)", "y (m)");
  top.AddSeries("desired", t.xd, t.yd, "#999999");
  top.AddSeries("flown", t.x, t.y, "#1f77b4");
  for (const auto& ob : sc.obstacles) {
    std::vector<double> ox, oy;
    for (int k = 0; k <= 64; ++k) {
      const double ang = 2 * M_PI * k / 64.0;
      ox.push_back(ob.center_W.x() + ob.radius_m * std::cos(ang));
      oy.push_back(ob.center_W.y() + ob.radius_m * std::sin(ang));
    }
    top.AddSeries("obstacle", ox, oy, "#d62728");
  }
  top.SetEqualAxes(true);
  top.Write(dir + "/" + stem + "_track.svg");
  app::SvgChart pos(sc.title + " (" + law + "): position", "t (s)", "m");
  pos.AddSeries("x", t.t, t.x, "#1f77b4");
  pos.AddSeries("x desired", t.t, t.xd, "#aec7e8");
  pos.AddSeries("y", t.t, t.y, "#2ca02c");
  pos.AddSeries("y desired", t.t, t.yd, "#98df8a");
  pos.AddSeries("z", t.t, t.z, "#d62728");
  pos.AddSeries("z desired", t.t, t.zd, "#ff9896");
  pos.Write(dir + "/" + stem + "_position.svg");
  app::SvgChart att(sc.title + " (" + law + "): attitude", "t (s)", "rad");
  att.AddSeries("roll", t.t, t.roll, "#1f77b4");
  att.AddSeries("pitch", t.t, t.pitch, "#2ca02c");
  att.AddSeries("yaw", t.t, t.yaw, "#d62728");
  att.Write(dir + "/" + stem + "_attitude.svg");
  app::SvgChart u(sc.title + " (" + law + "): rotor thrusts", "t (s)", "N");
  const char* colors[4] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd"};
  for (int i = 0; i < 4; ++i) u.AddSeries("M" + std::to_string(i + 1), t.t, t.thrust[i], colors[i]);
  u.Write(dir + "/" + stem + "_inputs.svg");
}

FlatOutput Hold(const Eigen::Vector3d& p) {
  FlatOutput y;
  y.p_W = p;
  return y;
}

std::vector<Scenario> Scenarios(const physics::Airframe& a, std::string* error) {
  std::vector<Scenario> out;
  {
    // 1: (0,0,0) -> (1,1,1), hold until the battery cannot, then an emergency landing.
    Scenario s;
    s.id = "1";
    s.title = "Scenario 1: hold (1,1,1) until the battery is empty";
    s.start = Eigen::Vector3d::Zero();
    s.start_on_ground = true;
    s.duration_s = 2000.0;
    auto climb = std::make_shared<control::PolynomialTrajectory>();
    control::PolynomialTrajectory::MinimumSnap({{0, 0, 0}, {1, 1, 1}}, {1.0, 1.0}, 0.0, climb.get(),
                                               error);
    auto landing = std::make_shared<double>(-1.0);
    s.setpoint = [climb, landing, a](double t, const physics::QuadrotorState& st) {
      // Land when the pack can no longer hold hover with 10 % margin in duty.
      if (*landing < 0.0) {
        const double v = physics::PackVoltage(a.battery, st.battery, st.battery.current_a);
        const double w = a.HoverRotorSpeed();
        const double duty = physics::VoltageForSpeed(a.motor, a.k_drag_nm_s2, w) / v;
        if (duty > 0.9 && t > 10.0) *landing = t;
      }
      if (*landing >= 0.0) {
        return control::EmergencyLandingSetpoint({1, 1}, st.body, 0.5, 0.0);
      }
      return climb->Evaluate(t);
    };
    s.done = [landing](const physics::QuadrotorState& st) { return *landing >= 0 && st.landed; };
    s.reset = [landing] { *landing = -1.0; };
    s.thesis_lqr = "0.0867 / 100 / 1020";
    s.thesis_obs = "0.0234 / 100 / 1020";
    out.push_back(s);
  }
  const double r = 0.5, w = 2 * M_PI / 20.0;  // 1 m diameter, one lap per 20 s
  auto circle = [r, w](double t, const physics::QuadrotorState&) {
    FlatOutput y;
    y.p_W = Eigen::Vector3d(r * std::cos(w * t), r * std::sin(w * t), 1.0);
    y.v_W = Eigen::Vector3d(-r * w * std::sin(w * t), r * w * std::cos(w * t), 0.0);
    y.a_W = Eigen::Vector3d(-r * w * w * std::cos(w * t), -r * w * w * std::sin(w * t), 0.0);
    return y;
  };
  {
    Scenario s;
    s.id = "2a";
    s.title = "Scenario 2a: circle, 1 m diameter at 1 m";
    s.start = Eigen::Vector3d(r, 0, 1);
    s.duration_s = 100.0;
    s.setpoint = circle;
    s.thesis_lqr = "0.0775 / 30.01 / 100";
    s.thesis_obs = "0.0295 / 28.40 / 100";
    out.push_back(s);
    s.id = "2b";
    s.title = "Scenario 2b: circle with two 40 s gusts";
    // Twice 40 s of 2 m/s gust with 10 s to recover in between.
    s.wind.gusts = {{5.0, 40.0, 2.0}, {55.0, 40.0, 2.0}};
    s.thesis_lqr = "0.1215 / 26.08 / 100";
    s.thesis_obs = "0.0718 / 24.22 / 100";
    out.push_back(s);
  }
  {
    Scenario s;
    s.id = "3";
    s.title = "Scenario 3: engine 1 fails at 15 s for 3 s at 10 m";
    s.start = Eigen::Vector3d(0, 0, 10);
    s.duration_s = 30.0;
    s.setpoint = [](double, const physics::QuadrotorState&) { return Hold({0, 0, 10}); };
    s.faults = {{physics::FaultWindow::Kind::kMotorThrust, 0, 0.0, 15.0, 3.0}};
    s.thesis_lqr = "crashes";
    s.thesis_obs = "recovers (min < 6 m) / 8.4 / 30";
    out.push_back(s);
  }
  {
    Scenario s;
    s.id = "4";
    s.title = "Scenario 4: 1000 m x 1000 m rectangle at 10 m";
    s.start = Eigen::Vector3d(0, 0, 10);
    auto square = std::make_shared<control::PolynomialTrajectory>();
    control::PolynomialTrajectory::StopAtWaypoints(
        {{0, 0, 10}, {1000, 0, 10}, {1000, 1000, 10}, {0, 1000, 10}, {0, 0, 10}}, {8.0, 2.0}, 50.0,
        0.0, square.get(), error);
    s.duration_s = square->duration_s() + 5.0;
    s.setpoint = [square](double t, const physics::QuadrotorState&) { return square->Evaluate(t); };
    s.thesis_lqr = "0.1026 / 35.74 / 675";
    s.thesis_obs = "0.0145 / 33.40 / 675";
    out.push_back(s);
  }
  {
    Scenario s;
    s.id = "5";
    s.title = "Scenario 5: circular obstacle, (50,35) to (51,65)";
    s.start = Eigen::Vector3d(50, 35, 10);
    s.obstacles = {control::Obstacle2D::Circle({50, 50}, 5.0)};
    auto plan = std::make_shared<control::PolynomialTrajectory>();
    control::PathOptimizerParams pp;
    pp.clearance_m = 1.5;
    pp.limits = {5.0, 3.0};
    control::PathResult path;
    if (!control::PlanAroundObstacles({50, 35, 10}, {51, 65, 10}, s.obstacles, pp, plan.get(),
                                      &path, error)) {
      return {};
    }
    s.duration_s = plan->duration_s() + 3.0;
    s.setpoint = [plan](double t, const physics::QuadrotorState&) { return plan->Evaluate(t); };
    s.thesis_lqr = "fails";
    s.thesis_obs = "- / 5.6 / 9.26";
    out.push_back(s);
  }
  (void)a;
  return out;
}

std::string Describe(const Outcome& o, const Scenario& sc) {
  char buf[200];
  std::snprintf(buf, sizeof(buf), "%.4f / %.2f / %.1f", o.iae_m_s, o.battery_pct, o.time_s);
  std::string s = buf;
  if (o.crashed) {
    s += ", crashed";
  } else if (!sc.faults.empty()) {
    std::snprintf(buf, sizeof(buf), ", recovered (min %.2f m)", o.min_altitude_m);
    s += buf;
  }
  if (sc.done && o.landed) s += ", landed";
  if (!sc.obstacles.empty()) {
    std::snprintf(buf, sizeof(buf), ", clearance %.2f m", o.min_clearance_m);
    s += buf;
  }
  return s;
}

}  // namespace

int RunCh3(const std::string& out_dir, bool thesis_gains) {
  const physics::Airframe a = physics::ThesisAirframe();
  std::string error;
  const std::vector<Scenario> scenarios = Scenarios(a, &error);
  if (scenarios.empty()) {
    std::fprintf(stderr, "ch3: cannot set the scenarios up: %s\n", error.c_str());
    return 1;
  }
  std::ostringstream md;
  md << "# Thesis chapter 3, reproduced\n\nAirframe `" << a.name << "`, controller at 200 Hz, "
     << "physics at 1 kHz, gains: " << (thesis_gains ? "thesis Tables 3.1/3.2" : "ours")
     << ".\nIAE = integral of |p_d - p| (m s); battery = % of capacity drawn; time in s.\n\n"
     << "| scenario | ours LQR | ours OBS | thesis LQR | thesis OBS |\n|---|---|---|---|---|\n";
  std::printf("%-54s | %-44s | %-44s | %-22s | %s\n", "scenario (IAE m s / battery % / time s)",
              "LQR (ours)", "OBS (ours)", "thesis LQR", "thesis OBS");
  for (const Scenario& sc : scenarios) {
    const Outcome lqr = FlyScenario(sc, a, control::ControlLaw::kLqr, thesis_gains);
    const Outcome obs = FlyScenario(sc, a, control::ControlLaw::kObs, thesis_gains);
    Plot(out_dir, "ch3_s" + sc.id + "_lqr", sc, "LQR", lqr);
    Plot(out_dir, "ch3_s" + sc.id + "_obs", sc, "OBS", obs);
    std::printf("%-54s | %-44s | %-44s | %-22s | %s\n", sc.title.c_str(), Describe(lqr, sc).c_str(),
                Describe(obs, sc).c_str(), sc.thesis_lqr.c_str(), sc.thesis_obs.c_str());
    std::fflush(stdout);
    md << "| " << sc.title << " | " << Describe(lqr, sc) << " | " << Describe(obs, sc) << " | "
       << sc.thesis_lqr << " | " << sc.thesis_obs << " |\n";
  }
  md << "\n## Plots\n\n";
  for (const Scenario& sc : scenarios) {
    md << "### " << sc.title << "\n\n";
    for (const char* law : {"lqr", "obs"}) {
      for (const char* kind : {"track", "position", "attitude", "inputs"}) {
        md << "![](ch3_s" << sc.id << "_" << law << "_" << kind << ".svg)\n";
      }
    }
    md << "\n";
  }
  std::ofstream(out_dir + "/ch3.md") << md.str();
  std::printf("wrote %s/ch3.md and %zu SVG plots\n", out_dir.c_str(), scenarios.size() * 8);
  return 0;
}

}  // namespace swarm::repro
