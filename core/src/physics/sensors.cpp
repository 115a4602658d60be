// Navigation sensor noise.
#include "swarm/physics/sensors.hpp"

namespace swarm::physics {

bool NavigationNoise::IsValid(std::string* error) const {
  if (position_m < 0 || velocity_m_s < 0 || attitude_rad < 0 || angular_rate_rad_s < 0) {
    if (error) *error = "sensor noise levels must be non-negative";
    return false;
  }
  return true;
}

Eigen::Vector3d NavigationSensors::Noise(double sigma) {
  const double x = normal_(rng_), y = normal_(rng_), z = normal_(rng_);
  return sigma * Eigen::Vector3d(x, y, z);
}

NavigationMeasurement NavigationSensors::Measure(const RigidBodyState& truth, double k) {
  NavigationMeasurement m;
  m.p_W = truth.p_W + Noise(k * noise_.position_m);
  m.v_W = truth.v_W + Noise(k * noise_.velocity_m_s);
  // Attitude error as a small rotation vector, applied in the body frame.
  const Eigen::Vector3d e = Noise(k * noise_.attitude_rad);
  const double angle = e.norm();
  const Eigen::Quaterniond dq = angle > 0.0
                                    ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, e / angle))
                                    : Eigen::Quaterniond::Identity();
  m.q_WB = (truth.q_WB * dq).normalized();
  m.w_B = truth.w_B + Noise(k * noise_.angular_rate_rad_s);
  return m;
}

}  // namespace swarm::physics
