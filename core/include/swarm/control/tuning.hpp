// Gain tuning of the optimal backstepping controller by a multi-objective genetic algorithm
// (thesis fig. 3.3): NSGA-II (pagmo2) over tracking error (IAE) and energy on training
// flights with the full physics, giving a Pareto front and one chosen point.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "swarm/control/controller.hpp"
#include "swarm/physics/airframe.hpp"

namespace swarm::control {

/// The tuned variables, x and y sharing gains: attitude c1, c2 (roll/pitch, yaw), position
/// c1, c2 (horizontal, vertical).
struct ObsGainVector {
  static constexpr int kSize = 8;
  static ObsGains ToGains(const std::vector<double>& x);
  static std::vector<double> FromGains(const ObsGains& g);
  static std::vector<double> LowerBounds();
  static std::vector<double> UpperBounds();
};

struct TuningParams {
  int population = 24;  ///< a multiple of 4, at least 8 (NSGA-II)
  int generations = 30;
  std::uint64_t seed = 42;
  double control_rate_hz = 200.0;

  bool IsValid(std::string* error) const;
};

struct TuningPoint {
  std::vector<double> x;   ///< ObsGainVector
  double iae_m_s = 0.0;    ///< sum over the training flights of the integral of |error|
  double energy_wh = 0.0;  ///< electrical energy drawn over them
};

struct TuningResult {
  std::vector<TuningPoint> front;  ///< non-dominated points, by increasing IAE
  TuningPoint chosen;              ///< the knee: closest to the utopia point once normalised
  int evaluations = 0;
};

/// Objectives of one gain vector: IAE and energy over three 10 s training flights: a step of
/// (1, 1, 1) m, the 1 m circle of thesis scenario 2a, and the step with a 1 rad yaw change at
/// half the control rate (robustness to slower control). Yaw error counts 0.5 m per rad.
/// Unstable gains get a large penalty rather than a NaN.
TuningPoint EvaluateGains(const physics::Airframe& airframe,
                          const std::vector<double>& x,
                          double control_rate_hz);

/// Runs NSGA-II. Deterministic for a seed. `on_generation(g, best_iae)`, if set, is called
/// after each generation (progress for long runs).
TuningResult TuneObsGains(const physics::Airframe& airframe,
                          const TuningParams& params,
                          const std::function<void(int, double)>& on_generation = nullptr);

/// The knee rule used by TuneObsGains: normalise both objectives over the front to [0, 1] and
/// take the point nearest (0, 0).
size_t KneePoint(const std::vector<TuningPoint>& front);

}  // namespace swarm::control
