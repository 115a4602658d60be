// Wind: a logarithmic mean profile (thesis eq. 2.36-2.37), MIL-F-8785C low-altitude Dryden
// turbulence, and gust windows. Seeded and deterministic.
//
// Dryden, as the standard gives it for h < 1000 ft (lengths and h in feet, converted here):
//   L_w = h,  L_u = L_v = h / (0.177 + 0.000823 h)^1.2,
//   sigma_w = 0.1 W20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4,
//   H_u(s) = sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u/V) s),
//   H_v(s) = sigma_v sqrt(L_v / (pi V)) (1 + sqrt(3) (L_v/V) s) / (1 + (L_v/V) s)^2, H_w alike,
// u along the mean wind, v across it (to its left), w up. (The thesis' printed eq. 2.39-2.41 mix
// feet and metres and misplace a square root; this is the standard's form.) Each filter is
// discretised exactly (zero-order hold, Van Loan's method for the noise) and scaled so that its
// stationary output variance is exactly sigma^2, which is what the continuous gains give.
//
// V is the speed of the air relative to the vehicle: for a hovering quadrotor the mean wind
// carries the frozen turbulence field past it. It is floored at min_airspeed_m_s, so a vehicle
// hovering in calm air still sees turbulence of the right variance, with the correlation time
// L / min_airspeed_m_s.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace swarm::physics {

struct GustWindow {
  double start_s = 0.0;
  double duration_s = 0.0;
  double amplitude_m_s = 0.0;  ///< added along the mean wind direction (x if calm)
};

struct WindParams {
  double speed_20ft_m_s = 0.0;      ///< W20: mean wind 20 ft (6.096 m) above ground
  double from_direction_deg = 0.0;  ///< where it blows from, clockwise from north
  bool turbulence = false;
  std::vector<GustWindow> gusts;
  double roughness_length_m = 0.15;  ///< z0 of the log profile (open country with bushes)
  double min_airspeed_m_s = 0.5;     ///< floor on V in the Dryden filters
  /// Turbulence is resampled this often and held in between. The shortest Dryden correlation
  /// time near the ground (L_w = 10 ft at 10 m/s) is 0.3 s, thirty times longer; the filters
  /// are discretised exactly for whatever interval elapsed, so the statistics do not change.
  double turbulence_period_s = 0.01;
};

/// Dryden length scales (m) and intensities (m/s) at a height, from the standard.
struct DrydenScales {
  double length_u_m, length_v_m, length_w_m;
  double sigma_u_m_s, sigma_v_m_s, sigma_w_m_s;
};
/// Heights below 10 ft or above 1000 ft are clamped to that range.
DrydenScales DrydenAt(double height_agl_m, double w20_m_s);

/// One Dryden forming filter, discretised for a step and a correlation time.
class DrydenFilter {
 public:
  explicit DrydenFilter(bool second_order) : second_order_(second_order) {}
  /// Advances by dt_s with correlation time T = L / V and standard deviation sigma.
  double Step(double dt_s, double correlation_time_s, double sigma, std::mt19937_64* rng);

 private:
  void Discretise(double dt_s, double correlation_time_s);
  bool second_order_;
  double cached_dt_ = -1.0, cached_T_ = -1.0;
  Eigen::Matrix2d Ad_ = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d Ld_ = Eigen::Matrix2d::Zero();       // Cholesky factor of the noise covariance
  Eigen::RowVector2d C_ = Eigen::RowVector2d::Zero();  // output row, unit stationary variance
  Eigen::Matrix2d Lp_ = Eigen::Matrix2d::Zero();       // Cholesky factor of the stationary P
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
  std::normal_distribution<double> normal_{0.0, 1.0};
};

class WindModel {
 public:
  WindModel(const WindParams& params, std::uint64_t seed);

  /// Mean wind at a height above ground (world frame, ENU), m/s.
  Eigen::Vector3d MeanAt(double height_agl_m) const;
  /// Gust velocity active at mission time t_s.
  Eigen::Vector3d GustAt(double t_s) const;
  /// Advances turbulence by dt_s and returns the total wind at the vehicle.
  /// @param v_vehicle_W vehicle velocity, for the airspeed V of the Dryden filters
  Eigen::Vector3d Step(double t_s,
                       double dt_s,
                       double height_agl_m,
                       const Eigen::Vector3d& v_vehicle_W);
  /// The last turbulence sample (u along the wind, v across, w up), m/s.
  const Eigen::Vector3d& turbulence_uvw() const { return uvw_; }
  const WindParams& params() const { return params_; }

 private:
  WindParams params_;
  Eigen::Vector2d toward_W_;  // unit horizontal direction the wind blows toward
  std::mt19937_64 rng_;
  DrydenFilter u_{false}, v_{true}, w_{true};
  Eigen::Vector3d uvw_ = Eigen::Vector3d::Zero();
  int steps_since_update_ = 0;
  double scales_height_m_ = -1.0;  // DrydenAt is cached: its powers are the costly part
  DrydenScales scales_{};
};

}  // namespace swarm::physics
