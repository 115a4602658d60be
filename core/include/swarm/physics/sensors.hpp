// Navigation sensors: what the flight software measures of the true state, with seeded white
// noise whose levels a sensor-noise fault multiplies.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "swarm/physics/rigid_body.hpp"

namespace swarm::physics {

/// Standard deviations of the measurement noise (1 sigma, per axis).
struct NavigationNoise {
  double position_m = 0.5;  ///< GNSS-class
  double velocity_m_s = 0.1;
  double attitude_rad = 0.005;        ///< small-angle rotation about each axis
  double angular_rate_rad_s = 0.002;  ///< gyro

  bool IsValid(std::string* error) const;
};

struct NavigationMeasurement {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();
};

class NavigationSensors {
 public:
  NavigationSensors(const NavigationNoise& noise, std::uint64_t seed) : noise_(noise), rng_(seed) {}

  /// One measurement of `truth`; `noise_multiplier` is ActiveFaults::sensor_noise.
  NavigationMeasurement Measure(const RigidBodyState& truth, double noise_multiplier);

 private:
  Eigen::Vector3d Noise(double sigma);
  NavigationNoise noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace swarm::physics
