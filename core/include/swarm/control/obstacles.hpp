// Obstacles in the horizontal plane as control and trajectory optimisation see them, and the
// reactive avoidance term of thesis eq. 3.28.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace swarm::control {

/// A vertical cylinder (circle in the plane) or a wall (segment with a half thickness).
struct Obstacle2D {
  enum class Kind { kCircle, kSegment };
  Kind kind = Kind::kCircle;
  Eigen::Vector2d center_W = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
  Eigen::Vector2d from_W = Eigen::Vector2d::Zero();
  Eigen::Vector2d to_W = Eigen::Vector2d::Zero();
  double half_thickness_m = 0.0;

  static Obstacle2D Circle(const Eigen::Vector2d& c, double r);
  static Obstacle2D Segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double half);
  /// Signed distance from p to the obstacle's surface (negative inside) and the outward unit
  /// direction at the nearest point.
  double Distance(const Eigen::Vector2d& p, Eigen::Vector2d* away = nullptr) const;
};

/// Smallest signed distance from p to any obstacle (+infinity if none).
double Clearance(const std::vector<Obstacle2D>& obstacles, const Eigen::Vector2d& p);

struct ReactiveParams {
  double influence_m = 8.0;  ///< obstacles farther than this exert nothing
  double gain_m3_s2 = 20.0;  ///< strength of the repulsion
  double max_accel_m_s2 = 6.0;

  bool IsValid(std::string* error) const;
};

/// Reactive avoidance (eq. 3.28) as the horizontal acceleration a_v added to the position
/// loop's command; the attitude it maps to is the roll/pitch correction phi_v, theta_v of the
/// equation (theta_v = a_v.x / g, phi_v = -a_v.y / g in the yaw frame). Repulsion grows as
/// (1/d - 1/d0) / d^2 inside the influence distance d0 and only acts while approaching; it
/// points away from the obstacle and around it (to the side the vehicle is on).
Eigen::Vector2d ReactiveAvoidance(const std::vector<Obstacle2D>& obstacles,
                                  const Eigen::Vector2d& p_W,
                                  const Eigen::Vector2d& v_W,
                                  const ReactiveParams& params);

}  // namespace swarm::control
