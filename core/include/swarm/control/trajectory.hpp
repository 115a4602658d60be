// Minimum-snap trajectories: piecewise 7th-order polynomials through waypoints, at rest at both
// ends, continuous to the 6th derivative (the Euler-Lagrange conditions of minimum snap), with
// segment times stretched until speed and acceleration limits hold.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/control/flatness.hpp"

namespace swarm::control {

struct TrajectoryLimits {
  double max_speed_m_s = 5.0;
  double max_accel_m_s2 = 3.0;
  bool IsValid(std::string* error) const;
};

class PolynomialTrajectory {
 public:
  /// Builds the minimum-snap trajectory through `waypoints_W` (at least 2), yaw constant.
  /// @returns false with *error if the waypoints are unusable (fewer than 2, repeated, NaN).
  static bool MinimumSnap(const std::vector<Eigen::Vector3d>& waypoints_W,
                          const TrajectoryLimits& limits,
                          double yaw_rad,
                          PolynomialTrajectory* out,
                          std::string* error);

  /// Flies leg by leg, stopping at every waypoint (corners of a survey pattern); each leg is
  /// split every `spacing_m` so that long legs cruise near the speed limit instead of
  /// following one slow rest-to-rest polynomial.
  static bool StopAtWaypoints(const std::vector<Eigen::Vector3d>& waypoints_W,
                              const TrajectoryLimits& limits,
                              double spacing_m,
                              double yaw_rad,
                              PolynomialTrajectory* out,
                              std::string* error);

  /// Flat output at time t (clamped to [0, duration]).
  FlatOutput Evaluate(double t_s) const;
  double duration_s() const { return duration_s_; }
  const std::vector<double>& segment_times() const { return times_; }
  /// Largest speed and acceleration, sampled every 10 ms.
  double PeakSpeed() const;
  double PeakAccel() const;

 private:
  void Solve(const std::vector<Eigen::Vector3d>& waypoints);
  // coefficients_[segment] is 8 x 3: column = axis, row k multiplies tau^k, tau = t / T.
  std::vector<Eigen::Matrix<double, 8, 3>> coefficients_;
  std::vector<double> times_;
  double duration_s_ = 0.0;
  double yaw_rad_ = 0.0;
};

}  // namespace swarm::control
