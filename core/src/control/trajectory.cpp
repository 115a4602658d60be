// Minimum-snap polynomial trajectories.
#include "swarm/control/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace swarm::control {
namespace {

constexpr int kCoeffs = 8;  // 7th order

// d^n/dtau^n of tau^k at tau, as a row over k.
Eigen::Matrix<double, 1, kCoeffs> DerivativeRow(int n, double tau) {
  Eigen::Matrix<double, 1, kCoeffs> row = Eigen::Matrix<double, 1, kCoeffs>::Zero();
  for (int k = n; k < kCoeffs; ++k) {
    double factor = 1.0;
    for (int j = 0; j < n; ++j) factor *= k - j;
    row(k) = factor * std::pow(tau, k - n);
  }
  return row;
}

}  // namespace

bool TrajectoryLimits::IsValid(std::string* error) const {
  if (!(max_speed_m_s > 0.0) || !(max_accel_m_s2 > 0.0)) {
    if (error) *error = "speed and acceleration limits must be positive";
    return false;
  }
  return true;
}

void PolynomialTrajectory::Solve(const std::vector<Eigen::Vector3d>& w) {
  const int segments = static_cast<int>(w.size()) - 1;
  const int n = kCoeffs * segments;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 3);
  int row = 0;
  auto put = [&](int seg, int deriv, double tau, double scale) {
    M.block(row, kCoeffs * seg, 1, kCoeffs) += scale * DerivativeRow(deriv, tau);
  };
  for (int s = 0; s < segments; ++s) {  // positions at both ends of every segment
    put(s, 0, 0.0, 1.0);
    b.row(row++) = w[s].transpose();
    put(s, 0, 1.0, 1.0);
    b.row(row++) = w[s + 1].transpose();
  }
  for (int d = 1; d <= 3; ++d) {  // at rest at the start and the end (velocity .. jerk)
    put(0, d, 0.0, 1.0);
    ++row;
    put(segments - 1, d, 1.0, 1.0);
    ++row;
  }
  for (int s = 0; s + 1 < segments; ++s) {  // derivatives 1..6 continuous at inner knots
    for (int d = 1; d <= 6; ++d) {
      // In time units (1/T_s^d) d^d p_s(1) = (1/T_{s+1}^d) d^d p_{s+1}(0); multiplied by
      // T_s^d so that rows stay of order one for long segments.
      put(s, d, 1.0, 1.0);
      put(s + 1, d, 0.0, -std::pow(times_[s] / times_[s + 1], d));
      ++row;
    }
  }
  const Eigen::MatrixXd c = M.fullPivLu().solve(b);
  coefficients_.assign(segments, Eigen::Matrix<double, 8, 3>::Zero());
  for (int s = 0; s < segments; ++s) coefficients_[s] = c.block<kCoeffs, 3>(kCoeffs * s, 0);
  duration_s_ = 0.0;
  for (double t : times_) duration_s_ += t;
}

bool PolynomialTrajectory::MinimumSnap(const std::vector<Eigen::Vector3d>& waypoints,
                                       const TrajectoryLimits& limits,
                                       double yaw_rad,
                                       PolynomialTrajectory* out,
                                       std::string* error) {
  if (!limits.IsValid(error)) return false;
  if (waypoints.size() < 2) {
    if (error) *error = "a trajectory needs at least 2 waypoints";
    return false;
  }
  PolynomialTrajectory t;
  t.yaw_rad_ = yaw_rad;
  for (size_t i = 0; i + 1 < waypoints.size(); ++i) {
    if (!waypoints[i].allFinite() || !waypoints[i + 1].allFinite()) {
      if (error) *error = "waypoint " + std::to_string(i) + " is not finite";
      return false;
    }
    const double d = (waypoints[i + 1] - waypoints[i]).norm();
    if (d < 1e-6) {
      if (error)
        *error = "waypoints " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide";
      return false;
    }
    // A first guess: cruise segments at the speed limit, the first and last ones long enough
    // to speed up and slow down; the stretch below makes the limits hold.
    const bool end = i == 0 || i + 2 == waypoints.size();
    t.times_.push_back(
        end ? std::max(1.5 * d / limits.max_speed_m_s, 2.0 * std::sqrt(d / limits.max_accel_m_s2))
            : d / limits.max_speed_m_s);
  }
  for (int iter = 0; iter < 20; ++iter) {
    t.Solve(waypoints);
    const double over = std::max(t.PeakSpeed() / limits.max_speed_m_s,
                                 std::sqrt(t.PeakAccel() / limits.max_accel_m_s2));
    if (over <= 1.0) break;
    // Speed scales as 1/T and acceleration as 1/T^2: stretching by `over` fixes both.
    for (double& s : t.times_) s *= over * 1.01;
  }
  *out = std::move(t);
  return true;
}

bool PolynomialTrajectory::StopAtWaypoints(const std::vector<Eigen::Vector3d>& waypoints,
                                           const TrajectoryLimits& limits,
                                           double spacing_m,
                                           double yaw_rad,
                                           PolynomialTrajectory* out,
                                           std::string* error) {
  if (waypoints.size() < 2 || !(spacing_m > 0.0)) {
    if (error) *error = "a trajectory needs at least 2 waypoints and a positive spacing";
    return false;
  }
  PolynomialTrajectory all;
  all.yaw_rad_ = yaw_rad;
  for (size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const Eigen::Vector3d a = waypoints[i], b = waypoints[i + 1];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing_m)));
    std::vector<Eigen::Vector3d> leg;
    for (int k = 0; k <= pieces; ++k)
      leg.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
    PolynomialTrajectory part;
    if (!MinimumSnap(leg, limits, yaw_rad, &part, error)) {
      if (error) *error = "leg " + std::to_string(i) + ": " + *error;
      return false;
    }
    all.coefficients_.insert(all.coefficients_.end(), part.coefficients_.begin(),
                             part.coefficients_.end());
    all.times_.insert(all.times_.end(), part.times_.begin(), part.times_.end());
    all.duration_s_ += part.duration_s_;
  }
  *out = std::move(all);
  return true;
}

FlatOutput PolynomialTrajectory::Evaluate(double t) const {
  FlatOutput y;
  y.yaw_rad = yaw_rad_;
  t = std::clamp(t, 0.0, duration_s_);
  size_t s = 0;
  while (s + 1 < times_.size() && t > times_[s]) t -= times_[s++];
  const double T = times_[s];
  const double tau = std::clamp(t / T, 0.0, 1.0);
  const auto& c = coefficients_[s];
  y.p_W = (DerivativeRow(0, tau) * c).transpose();
  y.v_W = (DerivativeRow(1, tau) * c).transpose() / T;
  y.a_W = (DerivativeRow(2, tau) * c).transpose() / (T * T);
  y.j_W = (DerivativeRow(3, tau) * c).transpose() / (T * T * T);
  return y;
}

double PolynomialTrajectory::PeakSpeed() const {
  double peak = 0.0;
  for (double t = 0.0; t <= duration_s_; t += 0.01) peak = std::max(peak, Evaluate(t).v_W.norm());
  return peak;
}

double PolynomialTrajectory::PeakAccel() const {
  double peak = 0.0;
  for (double t = 0.0; t <= duration_s_; t += 0.01) peak = std::max(peak, Evaluate(t).a_W.norm());
  return peak;
}

}  // namespace swarm::control
