// Cost of one 1 kHz physics step: RK4 rigid body, four motors, battery, Dryden wind.
//   build/bin/swarm_bench_physics --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "swarm/physics/quadrotor.hpp"
#include "swarm/physics/wind.hpp"

namespace swarm::physics {
namespace {

void Report(benchmark::State& state, double dt_s) {
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * dt_s, benchmark::Counter::kIsRate);
}

// The full step the agent runs: wind (mean + turbulence), motors and battery, rigid body.
void BM_FullStep(benchmark::State& state, Airframe airframe) {
  WindParams wp;
  wp.speed_20ft_m_s = 5.0;
  wp.turbulence = true;
  WindModel wind(wp, 1);
  Quadrotor q(airframe, nullptr, QuadrotorOptions{});
  q.Reset(Eigen::Vector3d(0, 0, 50), 0.0);
  q.TrimHover();
  const ActiveFaults none;
  const double pwm = PwmFromDuty(q.HoverDuty());
  const std::array<double, kRotors> cmd = {pwm, pwm + 3.0, pwm - 3.0, pwm};
  for (auto _ : state) {
    const auto& s = q.state();
    const Eigen::Vector3d w = wind.Step(s.time_s, 1e-3, s.body.p_W.z(), s.body.v_W);
    q.StepPwm(cmd, w, none);
    benchmark::DoNotOptimize(q.state().body.p_W);
  }
  Report(state, 1e-3);
}
BENCHMARK_CAPTURE(BM_FullStep, thesis, ThesisAirframe());
BENCHMARK_CAPTURE(BM_FullStep, sar_1_5kg, Sar15Airframe());

// The same without turbulence: what the Dryden filters cost.
void BM_StepCalm(benchmark::State& state) {
  Quadrotor q(ThesisAirframe(), nullptr, QuadrotorOptions{});
  q.Reset(Eigen::Vector3d(0, 0, 50), 0.0);
  q.TrimHover();
  const ActiveFaults none;
  const double pwm = PwmFromDuty(q.HoverDuty());
  for (auto _ : state) {
    q.StepPwm({pwm, pwm, pwm, pwm}, Eigen::Vector3d::Zero(), none);
    benchmark::DoNotOptimize(q.state().body.p_W);
  }
  Report(state, 1e-3);
}
BENCHMARK(BM_StepCalm);

void BM_RigidBodyRk4(benchmark::State& state) {
  RigidBodyState s;
  s.w_B = Eigen::Vector3d(1, 2, 3);
  const Eigen::Vector3d J(0.00065, 0.00065, 0.0014);
  auto wrench = [](double, const RigidBodyState&) { return Wrench{}; };
  for (auto _ : state) {
    StepRk4(0.26, J, 1e-3, wrench, &s);
    benchmark::DoNotOptimize(s.q_WB);
  }
}
BENCHMARK(BM_RigidBodyRk4);

void BM_Turbulence(benchmark::State& state) {
  WindParams wp;
  wp.speed_20ft_m_s = 5.0;
  wp.turbulence = true;
  WindModel wind(wp, 1);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(wind.Step(t, 1e-3, 50.0, Eigen::Vector3d::Zero()));
    t += 1e-3;
  }
}
BENCHMARK(BM_Turbulence);

}  // namespace
}  // namespace swarm::physics

BENCHMARK_MAIN();
