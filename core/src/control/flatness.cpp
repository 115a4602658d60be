// Flatness maps.
#include "swarm/control/flatness.hpp"

#include <cmath>

#include "swarm/physics/airframe.hpp"

namespace swarm::control {
namespace {

// Shortest rotation taking +z to the unit vector n (eq. 3.8); n = -z has no unique one.
Eigen::Quaterniond TiltTo(const Eigen::Vector3d& n) {
  const double c = n.z();
  if (c < -1.0 + 1e-12) return Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);  // upside down about x
  const double s = std::sqrt(2.0 * (1.0 + c));
  return Eigen::Quaterniond(0.5 * s, -n.y() / s, n.x() / s, 0.0);  // (1 + c, z x n) / s
}

double TiltTwist(const Eigen::Vector3d& n, const Eigen::Vector3d& dn) {
  return n.z() > -1.0 + 1e-9 ? (n.y() * dn.x() - n.x() * dn.y()) / (1.0 + n.z()) : 0.0;
}

}  // namespace

double YawOf(const Eigen::Quaterniond& q) {
  // q = q_tilt (x, y parts only, zero z) * q_yaw: with q_yaw = (cos h, 0, 0, sin h) the
  // product's w and z are cos h * t_w and sin h * t_w.
  const Eigen::Vector3d z_B = q * Eigen::Vector3d::UnitZ();
  const Eigen::Quaterniond tilt = TiltTo(z_B);
  const Eigen::Quaterniond yaw = tilt.conjugate() * q;
  return 2.0 * std::atan2(yaw.z(), yaw.w());
}

FlatState StateFromFlat(const FlatOutput& y, double m, const Eigen::Quaterniond& fallback) {
  FlatState x;
  const Eigen::Vector3d f = y.a_W + physics::kGravity * Eigen::Vector3d::UnitZ();  // eq. 3.4
  const double norm = f.norm();
  if (norm < 1e-6 * physics::kGravity) {
    x.free_fall = true;
    x.q_WB = fallback;
    return x;
  }
  x.thrust_n = m * norm;
  const Eigen::Vector3d z_B = f / norm;
  x.q_WB =
      (TiltTo(z_B) * Eigen::Quaterniond(Eigen::AngleAxisd(y.yaw_rad, Eigen::Vector3d::UnitZ())))
          .normalized();  // eq. 3.9
  // Body rates from the jerk: dz_B/dt = (j - (j . z_B) z_B) / |f|, and dz_B/dt = w x z_B, so the
  // body-frame x, y rates are (-(dz_B . y_B), dz_B . x_B); the yaw rate adds about z_B.
  const Eigen::Vector3d dz = (y.j_W - y.j_W.dot(z_B) * z_B) / norm;
  const Eigen::Matrix3d R = x.q_WB.toRotationMatrix();
  const Eigen::Vector3d x_B = R.col(0), y_B = R.col(1);
  x.w_B.x() = -dz.dot(y_B);
  x.w_B.y() = dz.dot(x_B);
  // q = q_tilt * q_yaw gives w_B = R_yaw' w_tilt + yaw_rate z, and the shortest-rotation tilt
  // twists about z at (n_y n_x' - n_x n_y') / (1 + n_z) with n = z_B.
  x.w_B.z() = y.yaw_rate_rad_s + TiltTwist(z_B, dz);
  return x;
}

FlatOutput FlatFromState(const FlatState& x,
                         double m,
                         const Eigen::Vector3d& p_W,
                         const Eigen::Vector3d& v_W) {
  FlatOutput y;
  y.p_W = p_W;
  y.v_W = v_W;
  const Eigen::Vector3d z_B = x.q_WB * Eigen::Vector3d::UnitZ();
  y.a_W = x.thrust_n / m * z_B - physics::kGravity * Eigen::Vector3d::UnitZ();
  y.yaw_rad = YawOf(x.q_WB);
  // Jerk perpendicular to the thrust from the body rates (thrust rate unknown: along-thrust
  // jerk is zero), the inverse of the map above.
  const Eigen::Matrix3d R = x.q_WB.toRotationMatrix();
  const Eigen::Vector3d dz = x.w_B.y() * R.col(0) - x.w_B.x() * R.col(1);
  y.j_W = x.thrust_n / m * dz;
  y.yaw_rate_rad_s = x.w_B.z() - TiltTwist(z_B, dz);
  return y;
}

}  // namespace swarm::control
