// NSGA-II tuning of the backstepping gains.
#include "swarm/control/tuning.hpp"

#include <algorithm>
#include <cmath>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include "swarm/physics/quadrotor.hpp"

namespace swarm::control {
namespace {

constexpr double kPenalty = 1e3;

// Flies one training flight and adds its IAE and energy.
void Train(const physics::Airframe& a,
           const ControllerParams& params,
           double rate_hz,
           bool circle,
           double yaw_rad,
           TuningPoint* out) {
  physics::Quadrotor q(a, nullptr, physics::QuadrotorOptions{});
  const double r = 0.5, w = 2.0 * M_PI / 10.0;
  q.Reset(circle ? Eigen::Vector3d(r, 0, 1) : Eigen::Vector3d(0, 0, 10), 0.0);
  q.TrimHover();
  FlightController c(a, params);
  const double dt = q.options().dt_s;
  const int every = std::max(1, static_cast<int>(std::lround(1.0 / (rate_hz * dt))));
  const physics::ActiveFaults none;
  const double seconds = 10.0;
  const double ah0 = q.state().battery.discharged_ah;
  for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
    const double t = q.state().time_s;
    FlatOutput sp;
    if (circle) {
      sp.p_W = Eigen::Vector3d(r * std::cos(w * t), r * std::sin(w * t), 1.0);
      sp.v_W = Eigen::Vector3d(-r * w * std::sin(w * t), r * w * std::cos(w * t), 0.0);
      sp.a_W = Eigen::Vector3d(-r * w * w * std::cos(w * t), -r * w * w * std::sin(w * t), 0.0);
    } else {
      sp.p_W = Eigen::Vector3d(1, 1, 11);
      sp.yaw_rad = yaw_rad;
    }
    if (k % every == 0) {
      const auto& s = q.state();
      const double v = physics::PackVoltage(a.battery, s.battery, s.battery.current_a);
      c.Update(s.body, sp, v, every * dt);
    }
    q.StepPwm(c.output().pwm_us, Eigen::Vector3d::Zero(), none);
    // Yaw error counts half a metre per radian.
    const double e =
        (q.state().body.p_W - sp.p_W).norm() +
        0.5 * std::abs(std::remainder(YawOf(q.state().body.q_WB) - sp.yaw_rad, 2.0 * M_PI));
    if (!std::isfinite(e) || e > 20.0 || q.state().crashed) {
      out->iae_m_s += kPenalty;
      out->energy_wh += kPenalty;
      return;
    }
    out->iae_m_s += e * dt;
  }
  // Energy: charge drawn times the nominal pack voltage.
  out->energy_wh += (q.state().battery.discharged_ah - ah0) * a.battery.cells * 3.7;
}

struct Problem {
  physics::Airframe airframe;
  double rate_hz = 200.0;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const TuningPoint p = EvaluateGains(airframe, x, rate_hz);
    return {p.iae_m_s, p.energy_wh};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {ObsGainVector::LowerBounds(), ObsGainVector::UpperBounds()};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
};

}  // namespace

ObsGains ObsGainVector::ToGains(const std::vector<double>& x) {
  ObsGains g;
  g.attitude_c1 = Eigen::Vector3d(x[0], x[0], x[1]);
  g.attitude_c2 = Eigen::Vector3d(x[2], x[2], x[3]);
  g.position_c1 = Eigen::Vector3d(x[4], x[4], x[5]);
  g.position_c2 = Eigen::Vector3d(x[6], x[6], x[7]);
  return g;
}

std::vector<double> ObsGainVector::FromGains(const ObsGains& g) {
  return {g.attitude_c1.x(), g.attitude_c1.z(), g.attitude_c2.x(), g.attitude_c2.z(),
          g.position_c1.x(), g.position_c1.z(), g.position_c2.x(), g.position_c2.z()};
}

std::vector<double> ObsGainVector::LowerBounds() { return {2, 1, 4, 2, 0.3, 0.3, 0.3, 0.3}; }
std::vector<double> ObsGainVector::UpperBounds() { return {30, 12, 60, 30, 4, 4, 6, 6}; }

bool TuningParams::IsValid(std::string* error) const {
  if (population < 8 || population % 4 != 0 || generations < 1 || !(control_rate_hz >= 50.0)) {
    if (error) *error = "tuning: population a multiple of 4, at least 8; generations >= 1";
    return false;
  }
  return true;
}

TuningPoint EvaluateGains(const physics::Airframe& a,
                          const std::vector<double>& x,
                          double rate_hz) {
  TuningPoint p;
  p.x = x;
  ControllerParams params;
  params.law = ControlLaw::kObs;
  params.obs = ObsGainVector::ToGains(x);
  Train(a, params, rate_hz, false, 0.0, &p);
  Train(a, params, rate_hz, true, 0.0, &p);
  // Robustness: the same step with a 1 rad yaw change at half the rate.
  Train(a, params, 0.5 * rate_hz, false, 1.0, &p);
  return p;
}

size_t KneePoint(const std::vector<TuningPoint>& front) {
  double lo0 = 1e300, hi0 = -1e300, lo1 = 1e300, hi1 = -1e300;
  for (const auto& p : front) {
    lo0 = std::min(lo0, p.iae_m_s);
    hi0 = std::max(hi0, p.iae_m_s);
    lo1 = std::min(lo1, p.energy_wh);
    hi1 = std::max(hi1, p.energy_wh);
  }
  size_t best = 0;
  double best_d = 1e300;
  for (size_t i = 0; i < front.size(); ++i) {
    const double u = hi0 > lo0 ? (front[i].iae_m_s - lo0) / (hi0 - lo0) : 0.0;
    const double v = hi1 > lo1 ? (front[i].energy_wh - lo1) / (hi1 - lo1) : 0.0;
    const double d = u * u + v * v;
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

TuningResult TuneObsGains(const physics::Airframe& airframe,
                          const TuningParams& params,
                          const std::function<void(int, double)>& on_generation) {
  TuningResult out;
  pagmo::problem problem{Problem{airframe, params.control_rate_hz}};
  pagmo::population pop{problem, static_cast<pagmo::population::size_type>(params.population),
                        static_cast<unsigned>(params.seed)};
  // The hand-set defaults join the first generation, so the front is never worse than them.
  pop.set_x(0, ObsGainVector::FromGains(ObsGains{}));
  // One generation per call: the algorithm keeps its random state between calls.
  pagmo::algorithm algo{pagmo::nsga2(1u, 0.95, 10.0, 1.0 / ObsGainVector::kSize, 50.0,
                                     static_cast<unsigned>(params.seed))};
  for (int g = 0; g < params.generations; ++g) {
    pop = algo.evolve(pop);
    if (on_generation) {
      double best = 1e300;
      for (const auto& f : pop.get_f()) best = std::min(best, f[0]);
      on_generation(g + 1, best);
    }
  }
  out.evaluations = static_cast<int>(pop.get_problem().get_fevals());
  const auto fronts = pagmo::fast_non_dominated_sorting(pop.get_f());
  for (auto idx : std::get<0>(fronts)[0]) {
    TuningPoint p;
    p.x = pop.get_x()[idx];
    p.iae_m_s = pop.get_f()[idx][0];
    p.energy_wh = pop.get_f()[idx][1];
    out.front.push_back(p);
  }
  std::sort(out.front.begin(), out.front.end(),
            [](const TuningPoint& a, const TuningPoint& b) { return a.iae_m_s < b.iae_m_s; });
  // Duplicates (the same individual twice) add nothing to a front.
  out.front.erase(std::unique(out.front.begin(), out.front.end(),
                              [](const TuningPoint& a, const TuningPoint& b) {
                                return a.iae_m_s == b.iae_m_s && a.energy_wh == b.energy_wh;
                              }),
                  out.front.end());
  out.chosen = out.front[KneePoint(out.front)];
  return out;
}

}  // namespace swarm::control
