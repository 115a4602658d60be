// Thesis chapter 4 reproduced (scenarios 1, 2 and 4): four quadrotors with the full physics and
// the OBS controller in a leader-follower diamond driven by the sliding-mode formation law;
// a gust; the leader's failure, a new leader elected over a simulated network, and the switch
// from diamond to triangle.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "repro.hpp"
#include "swarm/app/svg.hpp"
#include "swarm/brain/guidance.hpp"
#include "swarm/control/controller.hpp"
#include "swarm/control/formation.hpp"
#include "swarm/control/path_optimizer.hpp"
#include "swarm/control/trajectory.hpp"
#include "swarm/coordination/election.hpp"
#include "swarm/coordination/sim_network.hpp"
#include "swarm/physics/quadrotor.hpp"
#include "swarm/physics/wind.hpp"

namespace swarm::repro {
namespace {

constexpr int kAgents = 4;

struct Flight {
  std::vector<double> t, err_max;
  std::array<std::vector<double>, kAgents> x, y;
  double converged_s = -1;  // errors below 0.1 m from then on
  double min_separation_m = 1e9;
  double recovered_s = -1;    // after the gust, or after the new topology was commanded
  double gust_error_m = 0.0;  // largest formation error during the gust
  types::AgentId new_leader = types::kNoAgent;
  double elected_s = -1;

  // One sample of the plots (every 50 ms).
  void Record(double time_s,
              double error_m,
              const std::vector<std::unique_ptr<physics::Quadrotor>>& q) {
    t.push_back(time_s);
    err_max.push_back(error_m);
    for (int i = 0; i < kAgents; ++i) {
      x[i].push_back(q[i]->state().body.p_W.x());
      y[i].push_back(q[i]->state().body.p_W.y());
    }
  }
};

// The leader's path of scenario 1: (0, 0, 0) up to (0, 10, 10).
std::unique_ptr<control::PolynomialTrajectory> LeaderPath() {
  auto p = std::make_unique<control::PolynomialTrajectory>();
  std::string error;
  control::PolynomialTrajectory::MinimumSnap({{0, 0, 0.2}, {0, 10, 10}}, {1.5, 1.0}, 0.0, p.get(),
                                             &error);
  return p;
}

// scenario: 1 plain, 2 gust from 20 s to 25 s, 4 leader failure at 20 s. `favourite` (2-4):
// the follower with the best performance score after the leader (thesis election cases 1-3:
// Follower 1, 2 or 3 should take over); 0 for the default ranking.
Flight Fly(int scenario, int favourite = 0) {
  const physics::Airframe a = physics::ThesisAirframe();
  std::vector<Eigen::Vector2d> offsets = {{0, 0}, {-2, -2}, {0, -4}, {2, -2}};
  const std::vector<Eigen::Vector3d> starts = {{0, 0, 0}, {-3, 0, 0}, {-1, -1, 0}, {3, -4, 0}};
  std::vector<std::unique_ptr<physics::Quadrotor>> q;
  std::vector<std::unique_ptr<control::FlightController>> c;
  for (int i = 0; i < kAgents; ++i) {
    q.push_back(std::make_unique<physics::Quadrotor>(a, nullptr, physics::QuadrotorOptions{}));
    q.back()->Reset(starts[i], 0.0);
    c.push_back(std::make_unique<control::FlightController>(a, control::ControllerParams{}));
  }
  physics::WindParams wp;
  if (scenario == 2) wp.gusts = {{20.0, 5.0, 1.0}};
  physics::WindModel wind(wp, 3);
  const auto path = LeaderPath();
  control::SlidingModeParams smc;

  // The election runs over a simulated network among the four agents, 100 ms heartbeats.
  std::vector<types::AgentId> ids = {1, 2, 3, 4};
  std::vector<std::unique_ptr<coordination::Election>> el;
  for (auto id : ids) {
    el.push_back(
        std::make_unique<coordination::Election>(id, ids, coordination::ElectionParams{}, 11 + id));
    // The thesis' leader is agent 1; then the favourite, then the others.
    double score = id == 1 ? 1.0 : 0.9 - 0.1 * id;
    if (favourite != 0) score = id == 1 ? 1.0 : id == favourite ? 0.95 : 0.3;
    el.back()->SetScore(score);
    el.back()->Start(0.0);
  }
  coordination::SimNetwork<types::ElectionMessage> net({}, 5);

  Flight f;
  const double dt = 1e-3, fail_at = 20.0;
  int leader = 0;  // index of the agent flying the leader's path
  bool failed = false;
  std::vector<bool> alive(kAgents, true);
  Eigen::Vector2d leader_hold = Eigen::Vector2d::Zero();
  double topology_at = -1;
  Eigen::Vector2d lead_shift = Eigen::Vector2d::Zero();
  for (int k = 0; k < 45000; ++k) {
    const double t = k * dt;
    // Election messages.
    std::vector<types::ElectionMessage> out;
    for (const auto& [to, m] : net.Deliver(t)) {
      out.clear();
      el[to - 1]->OnMessage(m, t, &out);
      for (const auto& o : out) net.Send(to, o, ids, t);
    }
    if (k % 10 == 0) {
      for (int i = 0; i < kAgents; ++i) {
        if (!alive[i]) continue;
        out.clear();
        el[i]->Tick(t, &out);
        for (const auto& o : out) net.Send(ids[i], o, ids, t);
      }
    }
    if (scenario == 4 && !failed && t >= fail_at) {
      // The leader fails, announces it and makes an emergency landing (thesis alg. 4.2).
      failed = true;
      alive[leader] = false;
      net.Crash(ids[leader]);
      el[leader]->Leave();
      for (int i = 0; i < kAgents; ++i) {
        if (!alive[i]) continue;
        out.clear();
        el[i]->OnAnnouncedFailure(ids[leader], t, &out);
        for (const auto& o : out) net.Send(ids[i], o, ids, t);
      }
      leader_hold = q[leader]->state().body.p_W.head<2>();
    }
    if (failed && f.new_leader == types::kNoAgent) {
      // The survivors agree on a new leader: it takes over the path, the rest re-form.
      types::AgentId agreed = el[1]->leader();
      for (int i = 1; i < kAgents; ++i) {
        if (alive[i] && el[i]->leader() != agreed) agreed = types::kNoAgent;
      }
      if (agreed != types::kNoAgent) {
        f.new_leader = agreed;
        f.elected_s = t - fail_at;
        // The new leader carries on along the path from its own slot, not from where the
        // failed leader is coming down.
        lead_shift = offsets[agreed - 1];
        leader = agreed - 1;
        // Diamond to triangle (T(N-1)). The shape is in the leader's frame (x forward); the
        // formation heads north (+y), so turn it by 90 degrees, and give the left slot to the
        // follower further left so that nobody crosses.
        auto tri = control::ShapeOffsets(control::ShapeFor(3), 3, 4.0);
        for (auto& o : tri) o = Eigen::Vector2d(-o.y(), o.x());
        std::vector<int> rest;
        for (int i = 0; i < kAgents; ++i) {
          if (alive[i] && i != leader) rest.push_back(i);
        }
        std::sort(rest.begin(), rest.end(), [&](int u, int v) {
          return q[u]->state().body.p_W.x() < q[v]->state().body.p_W.x();
        });
        if (tri[1].x() > tri[2].x()) std::swap(tri[1], tri[2]);
        offsets[rest[0]] = tri[1];
        offsets[rest[1]] = tri[2];
        topology_at = t;
      }
    }
    // The leader's reference: the path, or a hover where it was once the path has ended.
    control::FlatOutput lead = path->Evaluate(std::min(t, path->duration_s()));
    lead.p_W.head<2>() += lead_shift;
    const auto& ls = q[leader]->state();
    double err_max = 0.0;
    for (int i = 0; i < kAgents; ++i) {
      const auto& s = q[i]->state();
      control::FlatOutput sp;
      if (!alive[i]) {
        sp = control::EmergencyLandingSetpoint(leader_hold, s.body, 0.7, 0.0);
      } else if (i == leader) {
        sp = lead;
      } else {
        // Followers: the sliding-mode law toward their slot around the leader (eq. 4.14).
        const Eigen::Vector2d acc = control::SlidingModeFormation(
            ls.body.p_W.head<2>(), ls.body.v_W.head<2>(), lead.a_W.head<2>(), 0.0, offsets[i],
            s.body.p_W.head<2>(), s.body.v_W.head<2>(), smc);
        sp.p_W << ls.body.p_W.head<2>() + offsets[i], lead.p_W.z();
        sp.v_W << ls.body.v_W.head<2>(), lead.v_W.z();
        sp.a_W << acc, lead.a_W.z();
        err_max = std::max(err_max, (sp.p_W.head<2>() - s.body.p_W.head<2>()).norm());
      }
      if (k % 5 == 0) {
        c[i]->Update(s.body, sp, physics::PackVoltage(a.battery, s.battery, s.battery.current_a),
                     5 * dt);
      }
      const Eigen::Vector3d w = wind.Step(t, dt, std::max(0.0, s.body.p_W.z()), s.body.v_W);
      q[i]->StepPwm(c[i]->output().pwm_us, w, {});
    }
    // Separation in 3-D among everyone airborne, the landing leader included.
    for (int i = 0; i < kAgents; ++i) {
      for (int j = i + 1; j < kAgents; ++j) {
        const auto& pi = q[i]->state().body.p_W;
        const auto& pj = q[j]->state().body.p_W;
        if (t > 3.0 && pi.z() > 0.5 && pj.z() > 0.5) {
          f.min_separation_m = std::min(f.min_separation_m, (pi - pj).norm());
        }
      }
    }
    if (t >= 20.0 && t < 25.0) f.gust_error_m = std::max(f.gust_error_m, err_max);
    if (err_max > 0.1)
      f.converged_s = -1;
    else if (f.converged_s < 0)
      f.converged_s = t;
    if (scenario == 2 && t > 25.0 && f.recovered_s < 0 && err_max < 0.1) f.recovered_s = t - 25.0;
    if (scenario == 4 && topology_at >= 0 && f.recovered_s < 0 && err_max < 0.1) {
      f.recovered_s = t - topology_at;
    }
    if (k % 50 == 0) f.Record(t, err_max, q);
  }
  return f;
}

// Scenario 3: no leader. Four agents on a ring with one extra edge (a diagonal) agree by
// consensus (eq. 4.7, follower form) on a 10 m square at 10 m wherever their average puts it.
Flight FlyLeaderless() {
  const physics::Airframe a = physics::ThesisAirframe();
  // The thesis lists (10,-10,0) twice (sic); the fourth corner (10,10,0) is what the square
  // needs, and two drones cannot start on one spot.
  const std::vector<Eigen::Vector3d> starts = {
      {10, -10, 0}, {-10, -10, 0}, {-10, 10, 0}, {10, 10, 0}};
  const std::vector<Eigen::Vector2d> offsets = {{5, -5}, {-5, -5}, {-5, 5}, {5, 5}};
  control::FormationGraph g;
  g.adjacency = Eigen::MatrixXd::Zero(kAgents, kAgents);
  for (int i = 0; i < kAgents; ++i) {
    g.adjacency(i, (i + 1) % kAgents) = g.adjacency((i + 1) % kAgents, i) = 1.0;
  }
  g.adjacency(0, 2) = g.adjacency(2, 0) = 1.0;  // the extra edge
  g.leaders = Eigen::VectorXd::Zero(kAgents);
  std::vector<std::unique_ptr<physics::Quadrotor>> q;
  std::vector<std::unique_ptr<control::FlightController>> c;
  for (int i = 0; i < kAgents; ++i) {
    q.push_back(std::make_unique<physics::Quadrotor>(a, nullptr, physics::QuadrotorOptions{}));
    q.back()->Reset(starts[i], 0.0);
    c.push_back(std::make_unique<control::FlightController>(a, control::ControllerParams{}));
  }
  Flight f;
  const double dt = 1e-3;
  for (int k = 0; k < 30000; ++k) {
    const double t = k * dt;
    std::vector<Eigen::Vector2d> x;
    for (const auto& v : q) x.push_back(v->state().body.p_W.head<2>());
    // The square the agents are converging on: centred at the mean of x_i - d_i.
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (int i = 0; i < kAgents; ++i) centre += (x[i] - offsets[i]) / kAgents;
    double err_max = 0.0;
    for (int i = 0; i < kAgents; ++i) {
      const auto& st = q[i]->state();
      control::FlatOutput sp;
      const Eigen::Vector2d ref =
          control::ConsensusReference(g, i, x, offsets, Eigen::Vector2d::Zero());
      // Climb to 10 m over the first 5 s while converging in the plane.
      sp.p_W << ref, std::min(10.0, 2.0 * t);
      sp.v_W.z() = t < 5.0 ? 2.0 : 0.0;
      if (k % 5 == 0) {
        c[i]->Update(st.body, sp, physics::PackVoltage(a.battery, st.battery, st.battery.current_a),
                     5 * dt);
      }
      q[i]->StepPwm(c[i]->output().pwm_us, Eigen::Vector3d::Zero(), {});
      err_max = std::max(err_max, (x[i] - (centre + offsets[i])).norm());
    }
    if (t > 1.0) f.min_separation_m = std::min(f.min_separation_m, control::MinimumSeparation(x));
    if (err_max > 0.1) {
      f.converged_s = -1;
    } else if (f.converged_s < 0) {
      f.converged_s = t;
    }
    if (k % 50 == 0) f.Record(t, err_max, q);
  }
  return f;
}

// Scenario 5, obstacle case 1 (alg. 4.1, "switch decentralized/distributed formation"): a
// diamond heading south at 10 m, 10 m apart, meets a circular obstacle (R = 10 m at (50, 50)).
// It splits into two teams with two leaders, as in the thesis: the leader and UAV 2 pass on the
// right (east), UAV 3 (the second team's leader) and UAV 4 on the left. Each team leader flies
// a path beside the obstacle (4 m clear of it) to its slot at the goal; its team mate holds its
// diamond offset from it, so each pair keeps its 10 m in x and y; past the obstacle the
// diamond is whole again at the goal.
Flight FlyObstacleSplit(double* clearance_m, double* restored_s) {
  const physics::Airframe a = physics::ThesisAirframe();
  const std::vector<Eigen::Vector3d> starts = {
      {50, 65, 10}, {60, 75, 10}, {50, 85, 10}, {40, 75, 10}};
  const Eigen::Vector3d shift(0, -50, 0);  // the leader's goal is (50, 15)
  const std::vector<control::Obstacle2D> obstacles = {control::Obstacle2D::Circle({50, 50}, 10)};
  // Team leaders (0 and 2) and who follows whom.
  const int team_leader[kAgents] = {0, 0, 2, 2};
  const double side[kAgents] = {+1.0, +1.0, -1.0, -1.0};  // east, west
  std::vector<brain::PathFollower> lead(kAgents);
  brain::GuidanceParams gp;
  gp.accel_m_s2 = 1.0;
  gp.corner_speed_m_s = 1.5;
  for (int i : {0, 2}) {
    lead[static_cast<size_t>(i)] = brain::PathFollower(gp);
    const double x = 50.0 + side[i] * 14.0;  // 4 m clear of the obstacle
    const Eigen::Vector3d goal = starts[static_cast<size_t>(i)] + shift;
    lead[static_cast<size_t>(i)].Set(starts[static_cast<size_t>(i)],
                                     {{{x, 62, 10}, 2.0, types::Mode::kTransit},
                                      {{x, 38, 10}, 2.0, types::Mode::kTransit},
                                      {goal, 2.0, types::Mode::kTransit}});
  }
  std::vector<std::unique_ptr<physics::Quadrotor>> q;
  std::vector<std::unique_ptr<control::FlightController>> c;
  for (int i = 0; i < kAgents; ++i) {
    q.push_back(std::make_unique<physics::Quadrotor>(a, nullptr, physics::QuadrotorOptions{}));
    q.back()->Reset(starts[static_cast<size_t>(i)], 0.0);
    q.back()->TrimHover();
    c.push_back(std::make_unique<control::FlightController>(a, control::ControllerParams{}));
  }
  Flight f;
  *clearance_m = 1e9;
  *restored_s = -1;
  const double dt = 1e-3;
  std::vector<control::FlatOutput> team_sp(kAgents);
  for (int k = 0; k < 60000; ++k) {
    const double t = k * dt;
    double err_max = 0.0;
    std::vector<Eigen::Vector2d> x;
    for (int i : {0, 2}) {
      if (k % 5 == 0) {
        team_sp[static_cast<size_t>(i)] = lead[static_cast<size_t>(i)].Step(
            q[static_cast<size_t>(i)]->state().body.p_W, 5 * dt, 0.0);
      }
    }
    for (int i = 0; i < kAgents; ++i) {
      const auto& st = q[static_cast<size_t>(i)]->state();
      const int l = team_leader[i];
      control::FlatOutput sp = team_sp[static_cast<size_t>(l)];
      if (i != l) {
        // The team mate: its diamond offset from its team leader's reference.
        sp.p_W += starts[static_cast<size_t>(i)] - starts[static_cast<size_t>(l)];
        err_max = std::max(err_max, (sp.p_W - st.body.p_W).norm());
      }
      if (k % 5 == 0) {
        c[static_cast<size_t>(i)]->Update(
            st.body, sp, physics::PackVoltage(a.battery, st.battery, st.battery.current_a), 5 * dt);
      }
      q[static_cast<size_t>(i)]->StepPwm(c[static_cast<size_t>(i)]->output().pwm_us,
                                         Eigen::Vector3d::Zero(), {});
      x.push_back(q[static_cast<size_t>(i)]->state().body.p_W.head<2>());
      *clearance_m = std::min(*clearance_m, control::Clearance(obstacles, x.back()));
    }
    double slot_err = 0.0;
    for (int i = 0; i < kAgents; ++i) {
      slot_err = std::max(slot_err, (q[static_cast<size_t>(i)]->state().body.p_W -
                                     (starts[static_cast<size_t>(i)] + shift))
                                        .norm());
    }
    f.min_separation_m = std::min(f.min_separation_m, control::MinimumSeparation(x));
    if (*restored_s < 0 && slot_err < 0.5) *restored_s = t;  // everyone in its slot past it
    if (k % 50 == 0) f.Record(t, std::max(err_max, 0.0), q);
  }
  return f;
}

// Scenario 5, cases 2 and 3 (alg. 4.1, "switch line formation"): the diamond meets obstacles it
// cannot pass in formation (two circles 6 m apart, case 3 also a wall). The leader flies its
// own path around them (Ceres); once an obstacle is within 25 m of the leader, the followers
// blend in 5 s from their diamond slots to a line behind it, each 10 m further back along the
// track the leader actually flew (so the line goes where the leader went); once the leader is
// past every obstacle they blend back to the diamond in 10 s, except a follower whose slot
// would be within 2 m of an obstacle, which stays in line.
struct LineResult {
  Flight f;
  double to_line_s = -1.0, to_diamond_s = -1.0;  // when the switches were commanded
  double clearance_m = 1e9;
  int restored = 0;  // followers back in their diamond slot at the end
};

LineResult FlyObstacleLine(int which) {
  const physics::Airframe a = physics::ThesisAirframe();
  const std::vector<Eigen::Vector3d> starts = {
      {50, 75, 10}, {60, 85, 10}, {50, 95, 10}, {40, 85, 10}};
  const Eigen::Vector3d goal(50, 30, 10);
  std::vector<control::Obstacle2D> obstacles = {control::Obstacle2D::Circle({60, 63}, 10),
                                                control::Obstacle2D::Circle({60, 37}, 10)};
  if (which == 3) obstacles.push_back(control::Obstacle2D::Segment({40, 35}, {60, 35}, 0.25));
  control::PathOptimizerParams pp;
  pp.clearance_m = 2.0;
  pp.limits = {3.0, 2.0};
  control::PolynomialTrajectory lead;
  control::PathResult path;
  std::string error;
  control::PlanAroundObstacles(starts[0], goal, obstacles, pp, &lead, &path, &error);
  std::vector<Eigen::Vector2d> slot(kAgents);  // diamond offsets from the leader
  for (int i = 0; i < kAgents; ++i) slot[i] = (starts[i] - starts[0]).head<2>();
  // Places in the line: nearest behind the leader first.
  const std::vector<int> place = {0, 1, 3, 2};  // UAV 2 first, then UAV 4, then UAV 3
  std::vector<std::unique_ptr<physics::Quadrotor>> q;
  std::vector<std::unique_ptr<control::FlightController>> c;
  for (int i = 0; i < kAgents; ++i) {
    q.push_back(std::make_unique<physics::Quadrotor>(a, nullptr, physics::QuadrotorOptions{}));
    q.back()->Reset(starts[i], 0.0);
    q.back()->TrimHover();
    c.push_back(std::make_unique<control::FlightController>(a, control::ControllerParams{}));
  }
  // The leader's track as flown (breadcrumbs every 0.2 m, with their arc length).
  std::vector<Eigen::Vector2d> crumbs = {starts[0].head<2>()};
  std::vector<double> arc = {0.0};
  const Eigen::Vector2d back = Eigen::Vector2d(0, 1);  // behind the start: north
  auto along = [&](double s) -> Eigen::Vector2d {
    if (s <= 0.0) return crumbs.front() + back * (-s);
    const auto it = std::lower_bound(arc.begin(), arc.end(), s);
    if (it == arc.end()) return crumbs.back();
    const size_t j = static_cast<size_t>(it - arc.begin());
    if (j == 0) return crumbs.front();
    const double f = (s - arc[j - 1]) / std::max(1e-9, arc[j] - arc[j - 1]);
    return crumbs[j - 1] + f * (crumbs[j] - crumbs[j - 1]);
  };
  LineResult r;
  std::vector<Eigen::Vector2d> prev_target(kAgents);
  for (int i = 0; i < kAgents; ++i) prev_target[i] = starts[i].head<2>();
  const double dt = 1e-3;
  bool past = false;
  for (int k = 0; k < 70000; ++k) {
    const double t = k * dt;
    const Eigen::Vector2d lp = q[0]->state().body.p_W.head<2>();
    if ((lp - crumbs.back()).norm() >= 0.2) {
      arc.push_back(arc.back() + (lp - crumbs.back()).norm());
      crumbs.push_back(lp);
    }
    const double near = control::Clearance(obstacles, lp);
    if (r.to_line_s < 0 && near < 25.0) r.to_line_s = t;
    // Past: the leader is south of every obstacle and moving away from them.
    if (r.to_line_s >= 0 && !past && lp.y() < 34.0 && t > lead.duration_s() * 0.6) {
      past = true;
      r.to_diamond_s = t;
    }
    double err_max = 0.0;
    std::vector<Eigen::Vector2d> x;
    for (int i = 0; i < kAgents; ++i) {
      const auto& st = q[i]->state();
      control::FlatOutput sp;
      if (i == 0) {
        sp = lead.Evaluate(t);
      } else {
        const Eigen::Vector2d diamond = lp + slot[i];
        const Eigen::Vector2d line = along(arc.back() - 10.0 * place[i]);
        double w = 0.0;  // 0: diamond, 1: line
        if (r.to_line_s >= 0) w = std::min(1.0, (t - r.to_line_s) / 5.0);
        const bool blocked = control::Clearance(obstacles, goal.head<2>() + slot[i]) < 2.0;
        if (past && !blocked) w = std::max(0.0, 1.0 - (t - r.to_diamond_s) / 10.0);
        const Eigen::Vector2d target = (1.0 - w) * diamond + w * line;
        sp.p_W << target, 10.0;
        sp.v_W << (target - prev_target[i]) / dt, 0.0;
        prev_target[i] = target;
        err_max = std::max(err_max, (target - st.body.p_W.head<2>()).norm());
      }
      if (k % 5 == 0) {
        c[i]->Update(st.body, sp, physics::PackVoltage(a.battery, st.battery, st.battery.current_a),
                     5 * dt);
      }
      q[i]->StepPwm(c[i]->output().pwm_us, Eigen::Vector3d::Zero(), {});
      x.push_back(q[i]->state().body.p_W.head<2>());
      r.clearance_m = std::min(r.clearance_m, control::Clearance(obstacles, x.back()));
    }
    r.f.min_separation_m = std::min(r.f.min_separation_m, control::MinimumSeparation(x));
    if (k % 50 == 0) r.f.Record(t, err_max, q);
  }
  for (int i = 1; i < kAgents; ++i) {
    const Eigen::Vector2d p = q[i]->state().body.p_W.head<2>();
    if ((p - (q[0]->state().body.p_W.head<2>() + slot[i])).norm() < 1.0) ++r.restored;
  }
  return r;
}

void Plot(const std::string& dir,
          const std::string& stem,
          const std::string& title,
          const Flight& f) {
  app::SvgChart err(title + ": largest formation error", "t (s)", "m");
  err.AddSeries("max |e|", f.t, f.err_max, "#d62728");
  err.Write(dir + "/" + stem + "_error.svg");
  app::SvgChart top(title + ": tracks, top view", "x (m)", "y (m)");
  const char* colors[kAgents] = {"#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd"};
  for (int i = 0; i < kAgents; ++i) {
    top.AddSeries("UAV " + std::to_string(i + 1), f.x[i], f.y[i], colors[i]);
  }
  top.SetEqualAxes(true);
  top.Write(dir + "/" + stem + "_tracks.svg");
}

}  // namespace

int RunCh4(const std::string& out_dir) {
  std::ostringstream md;
  md << "# Thesis chapter 4, reproduced (scenarios 1-4, 5 case 1)\n\nFour quadrotors (airframe "
        "`thesis`, full physics, OBS controller at 200 Hz), followers driven by the "
        "sliding-mode formation law; converged = every follower's formation error below "
        "0.1 m from then on.\n\n| scenario | ours | thesis |\n|---|---|---|\n";
  const struct {
    int id;
    const char* title;
    const char* thesis;
  } runs[] = {
      {1, "Scenario 1: diamond, leader (0,0,0) to (0,10,10)", "errors converge in 13 s"},
      {2, "Scenario 2: the same with a 1 m/s gust from 20 s to 25 s",
       "errors back to zero 1 s after the gust"},
      {3, "Scenario 3: leaderless square with an extra edge, 10 m apart", "errors converge in 6 s"},
      {4, "Scenario 4: the leader fails at 20 s",
       "a follower becomes leader, diamond to "
       "triangle in about 30 s"}};
  for (const auto& r : runs) {
    const Flight f = r.id == 3 ? FlyLeaderless() : Fly(r.id);
    Plot(out_dir, "ch4_s" + std::to_string(r.id), r.title, f);
    char ours[256];
    if (r.id == 1 || r.id == 3) {
      std::snprintf(ours, sizeof(ours), "converged at %.1f s, min separation %.2f m", f.converged_s,
                    f.min_separation_m);
    } else if (r.id == 2) {
      std::snprintf(ours, sizeof(ours),
                    "largest error during the gust %.3f m, below 0.1 m %.1f s after it, min "
                    "separation %.2f m",
                    f.gust_error_m, f.recovered_s, f.min_separation_m);
    } else {
      std::snprintf(ours, sizeof(ours),
                    "UAV %d elected %.0f ms after the failure; triangle formed %.1f s later; min "
                    "separation %.2f m",
                    f.new_leader, 1e3 * f.elected_s, f.recovered_s, f.min_separation_m);
    }
    std::printf("%-60s %s  (thesis: %s)\n", r.title, ours, r.thesis);
    std::fflush(stdout);
    md << "| " << r.title << " | " << ours << " | " << r.thesis << " |\n";
  }
  // Election cases 1-3: the follower with the best score (battery, health, position) after the
  // failed leader takes over.
  for (int favourite : {2, 3, 4}) {
    const Flight f = Fly(4, favourite);
    char title[128], ours[256];
    std::snprintf(title, sizeof(title), "Scenario 4, election case %d: Follower %d ranks best",
                  favourite - 1, favourite - 1);
    std::snprintf(ours, sizeof(ours),
                  "UAV %d elected %.0f ms after the failure; triangle formed %.1f s later; min "
                  "separation %.2f m",
                  f.new_leader, 1e3 * f.elected_s, f.recovered_s, f.min_separation_m);
    char thesis[96];
    std::snprintf(thesis, sizeof(thesis), "Follower %d (UAV %d) takes over, triangle by t = 30 s",
                  favourite - 1, favourite);
    std::printf("%-60s %s  (thesis: %s)\n", title, ours, thesis);
    md << "| " << title << " | " << ours << " | " << thesis << " |\n";
  }
  {
    double clearance = 0, restored = 0;
    const Flight f = FlyObstacleSplit(&clearance, &restored);
    const char* title = "Scenario 5, case 1: diamond past a circular obstacle (R 10 m)";
    Plot(out_dir, "ch4_s5", title, f);
    char ours[256];
    // Which side each agent passed on: its x where its track crosses the obstacle's centre line.
    int left = 0, right = 0;
    for (int i = 0; i < kAgents; ++i) {
      for (size_t k = 1; k < f.y[i].size(); ++k) {
        if ((f.y[i][k - 1] - 50.0) * (f.y[i][k] - 50.0) <= 0.0) {
          (f.x[i][k] < 50.0 ? left : right)++;
          break;
        }
      }
    }
    std::snprintf(ours, sizeof(ours),
                  "two teams of two, %d passed left and %d right, re-formed at the goal %.1f s "
                  "after the start; closest to the obstacle %.2f m (2 m required), to each other "
                  "%.2f m",
                  left, right, restored, clearance, f.min_separation_m);
    std::printf("%-60s %s  (thesis: split into two teams, then restore)\n", title, ours);
    md << "| " << title << " | " << ours << " | split into two teams, then restore |\n";
  }
  for (int which : {2, 3}) {
    const LineResult r = FlyObstacleLine(which);
    const std::string title =
        which == 2 ? "Scenario 5, case 2: two circles 6 m apart (the diamond cannot pass)"
                   : "Scenario 5, case 3: case 2 and a wall from (40,35) to (60,35)";
    Plot(out_dir, "ch4_s5c" + std::to_string(which), title, r.f);
    char ours[320];
    std::snprintf(ours, sizeof(ours),
                  "diamond to line at %.1f s, back at %.1f s (%d of 3 followers in their diamond "
                  "slot at the end); closest to an obstacle %.2f m (2 m required), to each other "
                  "%.2f m",
                  r.to_line_s, r.to_diamond_s, r.restored, r.clearance_m, r.f.min_separation_m);
    const char* thesis = which == 2 ? "line in 5 s, back to the diamond in about 10 s"
                                    : "line kept past the wall until (50, 30), then the diamond";
    std::printf("%-60s %s  (thesis: %s)\n", title.c_str(), ours, thesis);
    md << "| " << title << " | " << ours << " | " << thesis << " |\n";
  }
  md << "\n![](ch4_s5c2_tracks.svg)\n![](ch4_s5c3_tracks.svg)\n![](ch4_s5_tracks.svg)\n![](ch4_s1_"
        "tracks.svg)\n![](ch4_s1_error.svg)\n![](ch4_s2_error."
        "svg)\n"
        "![](ch4_s3_tracks.svg)\n![](ch4_s3_error.svg)\n![](ch4_s4_tracks.svg)\n"
        "![](ch4_s4_error.svg)\n";
  std::ofstream(out_dir + "/ch4.md") << md.str();
  std::printf("wrote %s/ch4.md and its plots\n", out_dir.c_str());
  return 0;
}

}  // namespace swarm::repro
