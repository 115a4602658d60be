// Minimum-snap trajectories, Ceres path optimisation around obstacles, reactive avoidance.
#include <cmath>

#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include "fly.hpp"
#include "swarm/control/obstacles.hpp"
#include "swarm/control/path_optimizer.hpp"
#include "swarm/control/trajectory.hpp"

namespace swarm::control {
namespace {

TEST(TrajectoryTest, MinimumSnapPassesEveryWaypointAtRestAtTheEnds) {
  const std::vector<Eigen::Vector3d> w = {{0, 0, 0}, {1, 1, 1}, {4, 0, 2}, {4, 5, 2}};
  PolynomialTrajectory t;
  std::string error;
  ASSERT_TRUE(PolynomialTrajectory::MinimumSnap(w, {3.0, 2.0}, 0.0, &t, &error)) << error;
  double at = 0.0;
  for (size_t i = 0; i < w.size(); ++i) {
    EXPECT_TRUE(t.Evaluate(at).p_W.isApprox(w[i], 1e-6) || t.Evaluate(at).p_W.norm() < 1e-9)
        << "waypoint " << i << ": " << t.Evaluate(at).p_W.transpose();
    if (i < t.segment_times().size()) at += t.segment_times()[i];
  }
  EXPECT_LT(t.Evaluate(0.0).v_W.norm(), 1e-9);
  EXPECT_LT(t.Evaluate(t.duration_s()).v_W.norm(), 1e-9);
  EXPECT_LT(t.Evaluate(t.duration_s()).a_W.norm(), 1e-9);
}

TEST(TrajectoryTest, SmoothAcrossKnots) {
  const std::vector<Eigen::Vector3d> w = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}};
  PolynomialTrajectory t;
  std::string error;
  ASSERT_TRUE(PolynomialTrajectory::MinimumSnap(w, {4.0, 2.0}, 0.0, &t, &error));
  const double knot = t.segment_times()[0];
  const double h = 1e-7;
  const FlatOutput a = t.Evaluate(knot - h), b = t.Evaluate(knot + h);
  EXPECT_LT((a.v_W - b.v_W).norm(), 1e-5);
  EXPECT_LT((a.a_W - b.a_W).norm(), 1e-5);
  EXPECT_LT((a.j_W - b.j_W).norm(), 1e-4);
}

TEST(TrajectoryTest, RespectsSpeedAndAccelerationLimits) {
  const std::vector<Eigen::Vector3d> w = {
      {0, 0, 10}, {1000, 0, 10}, {1000, 1000, 10}, {0, 1000, 10}, {0, 0, 10}};
  const TrajectoryLimits limits{8.0, 2.0};
  PolynomialTrajectory t;
  std::string error;
  ASSERT_TRUE(PolynomialTrajectory::StopAtWaypoints(w, limits, 50.0, 0.0, &t, &error)) << error;
  EXPECT_LE(t.PeakSpeed(), limits.max_speed_m_s * 1.0001);
  EXPECT_LE(t.PeakAccel(), limits.max_accel_m_s2 * 1.0001);
  // It stops at each corner
  double at = 0.0;
  for (size_t s = 0; s < t.segment_times().size(); ++s) {
    at += t.segment_times()[s];
    if ((s + 1) % 20 == 0) {
      EXPECT_LT(t.Evaluate(at).v_W.norm(), 1e-6) << at;
    }
  }
  // And cruises: the 4 km perimeter within 40 % of its time at full speed.
  EXPECT_LE(t.duration_s(), 1.4 * 4000.0 / 8.0);
  std::cout << "[ figure ] 1 km square at <= 8 m/s, <= 2 m/s^2: " << t.duration_s() << " s\n";
}

TEST(TrajectoryTest, RejectsBadWaypoints) {
  PolynomialTrajectory t;
  std::string error;
  EXPECT_FALSE(PolynomialTrajectory::MinimumSnap({{0, 0, 0}}, {}, 0.0, &t, &error));
  EXPECT_EQ(error, "a trajectory needs at least 2 waypoints");
  EXPECT_FALSE(PolynomialTrajectory::MinimumSnap({{0, 0, 0}, {0, 0, 0}}, {}, 0.0, &t, &error));
  EXPECT_EQ(error, "waypoints 0 and 1 coincide");
}

TEST(PathOptimizerTest, LengthResidualJacobianIsExact) {
  std::unique_ptr<ceres::CostFunction> f(
      internal::NewLengthResidual(Eigen::Vector3d(1.0, 2.0, 0.5), 1e-3));
  ceres::NumericDiffOptions options;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(f.get(), no_manifolds, options);
  double a[3] = {0.3, -1.0, 2.0}, b[3] = {1.7, 0.4, 1.1};
  const double* params[2] = {a, b};
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(params, 1e-7, &results)) << results.error_log;
  // Its square is the weighted length of eq. 3.27 (smoothed by eps).
  double r = 0.0;
  f->Evaluate(params, &r, nullptr);
  const double d2 = 1.0 * 1.4 * 1.4 + 2.0 * 1.4 * 1.4 + 0.5 * 0.9 * 0.9;
  EXPECT_NEAR(r * r, std::sqrt(d2 + 1e-6), 1e-12);
}

TEST(PathOptimizerTest, ThesisScenario5GoesAroundTheObstacle) {
  // Thesis chapter 3 scenario 5: from (50, 35) to (51, 65) past a circular obstacle.
  const std::vector<Obstacle2D> obstacles = {Obstacle2D::Circle({50, 50}, 5.0)};
  PathOptimizerParams p;
  p.clearance_m = 1.5;
  PolynomialTrajectory traj;
  PathResult path;
  std::string error;
  ASSERT_TRUE(PlanAroundObstacles({50, 35, 10}, {51, 65, 10}, obstacles, p, &traj, &path, &error))
      << error;
  EXPECT_GE(path.min_clearance_m, 1.5 - 0.01);
  EXPECT_LE(path.length_m, 1.25 * std::hypot(1.0, 30.0));  // a detour, not a wander
  for (double t = 0.0; t <= traj.duration_s(); t += 0.01) {
    ASSERT_GT(Clearance(obstacles, traj.Evaluate(t).p_W.head<2>()), 0.5) << t;
  }
  EXPECT_LE(traj.PeakSpeed(), p.limits.max_speed_m_s * 1.0001);
  EXPECT_LE(traj.PeakAccel(), p.limits.max_accel_m_s2 * 1.0001);
  EXPECT_TRUE(traj.Evaluate(traj.duration_s()).p_W.isApprox(Eigen::Vector3d(51, 65, 10), 1e-6));
}

TEST(PathOptimizerTest, PolygonalObstacleAndFreeSpace) {
  PathOptimizerParams p;
  const auto free_path = OptimizePath({0, 0, 5}, {20, 0, 5}, {}, p);
  ASSERT_TRUE(free_path.ok) << free_path.message;
  EXPECT_NEAR(free_path.length_m, 20.0, 0.05);  // nothing in the way: straight
  const std::vector<Obstacle2D> wall = {Obstacle2D::Segment({10, -4}, {10, 6}, 0.5)};
  const auto around = OptimizePath({0, 0, 5}, {20, 0, 5}, wall, p);
  ASSERT_TRUE(around.ok) << around.message;
  EXPECT_GE(around.min_clearance_m, p.clearance_m - 0.01);
}

TEST(ReactiveTest, RepelsOnlyWhenCloseAndApproaching) {
  const std::vector<Obstacle2D> o = {Obstacle2D::Circle({10, 0}, 2.0)};
  const ReactiveParams p;
  // Heading at it from 5 m away (3 m from the surface): pushed back and around to the left.
  const Eigen::Vector2d a = ReactiveAvoidance(o, {5, 0}, {2, 0}, p);
  EXPECT_LT(a.x(), 0.0);
  EXPECT_GT(a.y(), 0.0);
  // Slightly to the right of the axis: around the right side instead.
  EXPECT_LT(ReactiveAvoidance(o, {5, -0.5}, {2, 0}, p).y(), 0.0);
  // Moving away, or far: nothing.
  EXPECT_EQ(ReactiveAvoidance(o, {5, 0}, {-2, 0}, p), Eigen::Vector2d::Zero());
  EXPECT_EQ(ReactiveAvoidance(o, {-20, 0}, {2, 0}, p), Eigen::Vector2d::Zero());
  // Bounded.
  EXPECT_LE(ReactiveAvoidance(o, {7.9, 0}, {5, 0}, p).norm(), p.max_accel_m_s2 + 1e-12);
}

TEST(ReactiveTest, KeepsAFlyingVehicleOffAnUnplannedObstacle) {
  // Given a straight trajectory through a cylinder nobody planned for
  const physics::Airframe a = physics::ThesisAirframe();
  physics::Quadrotor q(a, nullptr, physics::QuadrotorOptions{});
  q.Reset({0, 0.3, 5}, 0.0);
  q.TrimHover();
  FlightController c(a, ControllerParams{});
  const std::vector<Obstacle2D> o = {Obstacle2D::Circle({10, 0}, 1.0)};
  double closest = 1e9;
  // When the reactive term goes to the controller along the way
  const double dt = q.options().dt_s;
  const physics::ActiveFaults none;
  for (int k = 0; k < 25000; ++k) {
    const double t = k * dt;
    FlatOutput y = testing::Hold({std::min(1.0 * t, 20.0), 0.3, 5});
    y.v_W.x() = t < 20.0 ? 1.0 : 0.0;
    const auto& s = q.state();
    if (k % 5 == 0) {
      const Eigen::Vector2d dodge =
          ReactiveAvoidance(o, s.body.p_W.head<2>(), s.body.v_W.head<2>(), ReactiveParams{});
      c.Update(s.body, y, physics::PackVoltage(a.battery, s.battery, s.battery.current_a), 0.005,
               dodge);
    }
    q.StepPwm(c.output().pwm_us, Eigen::Vector3d::Zero(), none);
    closest = std::min(closest, Clearance(o, q.state().body.p_W.head<2>()));
  }
  // Then it never touches it, and it gets past to its goal
  EXPECT_GT(closest, 0.0);
  EXPECT_LT((q.state().body.p_W - Eigen::Vector3d(20, 0.3, 5)).norm(), 0.5);
  std::cout << "[ figure ] reactive avoidance closest approach " << closest << " m\n";
}

}  // namespace
}  // namespace swarm::control
