// Differential flatness of the quadrotor (thesis eq. 3.1-3.9): the flat outputs (x, y, z, yaw)
// and their derivatives give thrust, attitude and body rates.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace swarm::control {

/// A point of a flat-output trajectory, world frame (ENU).
struct FlatOutput {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d j_W = Eigen::Vector3d::Zero();  ///< jerk
  double yaw_rad = 0.0;
  double yaw_rate_rad_s = 0.0;
};

struct FlatState {
  double thrust_n = 0.0;  ///< collective thrust along +z_B
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();
  bool free_fall = false;  ///< thrust ~ 0: attitude is not determined by the trajectory
};

/// Thrust, attitude and body rates that fly `y`. The body z axis is along a + g z (eq. 3.4),
/// the attitude the shortest rotation from z to it (eq. 3.8) followed by the yaw (eq. 3.9).
/// In free fall (|a + g z| below 1e-6 of g) the thrust direction is undefined: the attitude
/// of `fallback` is kept and the rates are zero.
FlatState StateFromFlat(const FlatOutput& y,
                        double mass_kg,
                        const Eigen::Quaterniond& fallback = Eigen::Quaterniond::Identity());

/// Inverse: the acceleration and yaw that thrust and attitude produce, and jerk and yaw rate
/// from the body rates (for round trips and for estimating a flown trajectory).
FlatOutput FlatFromState(const FlatState& x,
                         double mass_kg,
                         const Eigen::Vector3d& p_W,
                         const Eigen::Vector3d& v_W);

/// Yaw of the shortest-tilt decomposition q = q_tilt * q_yaw(yaw) used above.
double YawOf(const Eigen::Quaterniond& q_WB);

}  // namespace swarm::control
