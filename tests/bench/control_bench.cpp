// Cost of the control update (position + attitude + allocation + ESC inverse) and of the
// trajectory optimisation of thesis chapter 3 scenario 5.
//   build/bin/swarm_bench_control --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "swarm/control/controller.hpp"
#include "swarm/control/path_optimizer.hpp"
#include "swarm/control/trajectory.hpp"

namespace swarm::control {
namespace {

void BM_ControlUpdate(benchmark::State& state, ControlLaw law) {
  const physics::Airframe a = physics::ThesisAirframe();
  ControllerParams p;
  p.law = law;
  p.lqr = DesignLqr(a);
  FlightController c(a, p);
  physics::RigidBodyState s;
  s.p_W = Eigen::Vector3d(0.1, -0.2, 9.9);
  s.v_W = Eigen::Vector3d(0.3, 0.1, -0.1);
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d(1, 1, 0).normalized()));
  s.w_B = Eigen::Vector3d(0.2, -0.1, 0.05);
  FlatOutput sp;
  sp.p_W = Eigen::Vector3d(1, 1, 10);
  sp.v_W = Eigen::Vector3d(0.5, 0, 0);
  sp.yaw_rad = 0.3;
  for (auto _ : state) {
    c.Update(s, sp, 11.8, 0.005);
    benchmark::DoNotOptimize(c.output().pwm_us);
    s.p_W.x() += 1e-9;  // keep the compiler from hoisting anything
  }
}
BENCHMARK_CAPTURE(BM_ControlUpdate, obs, ControlLaw::kObs);
BENCHMARK_CAPTURE(BM_ControlUpdate, lqr, ControlLaw::kLqr);

void BM_Scenario5Optimisation(benchmark::State& state) {
  const std::vector<Obstacle2D> obstacles = {Obstacle2D::Circle({50, 50}, 5.0)};
  PathOptimizerParams p;
  p.clearance_m = 1.5;
  for (auto _ : state) {
    PolynomialTrajectory t;
    PathResult path;
    std::string error;
    benchmark::DoNotOptimize(
        PlanAroundObstacles({50, 35, 10}, {51, 65, 10}, obstacles, p, &t, &path, &error));
  }
  state.SetLabel("Ceres path + minimum snap, 40 knots");
}
BENCHMARK(BM_Scenario5Optimisation)->Unit(benchmark::kMillisecond);

void BM_MinimumSnapSquare(benchmark::State& state) {
  for (auto _ : state) {
    PolynomialTrajectory t;
    std::string error;
    benchmark::DoNotOptimize(PolynomialTrajectory::StopAtWaypoints(
        {{0, 0, 10}, {1000, 0, 10}, {1000, 1000, 10}, {0, 1000, 10}, {0, 0, 10}}, {8.0, 2.0}, 50.0,
        0.0, &t, &error));
  }
  state.SetLabel("1 km square, 80 segments, limits checked every 10 ms");
}
BENCHMARK(BM_MinimumSnapSquare)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarm::control

BENCHMARK_MAIN();
