// Planar obstacles and reactive avoidance.
#include "swarm/control/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::control {

Obstacle2D Obstacle2D::Circle(const Eigen::Vector2d& c, double r) {
  Obstacle2D o;
  o.kind = Kind::kCircle;
  o.center_W = c;
  o.radius_m = r;
  return o;
}

Obstacle2D Obstacle2D::Segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double half) {
  Obstacle2D o;
  o.kind = Kind::kSegment;
  o.from_W = a;
  o.to_W = b;
  o.half_thickness_m = half;
  return o;
}

double Obstacle2D::Distance(const Eigen::Vector2d& p, Eigen::Vector2d* away) const {
  Eigen::Vector2d nearest = center_W;
  double inflate = radius_m;
  if (kind == Kind::kSegment) {
    const Eigen::Vector2d ab = to_W - from_W;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - from_W).dot(ab) / len2, 0.0, 1.0) : 0.0;
    nearest = from_W + s * ab;
    inflate = half_thickness_m;
  }
  const Eigen::Vector2d d = p - nearest;
  const double n = d.norm();
  if (away) *away = n > 1e-12 ? Eigen::Vector2d(d / n) : Eigen::Vector2d(1.0, 0.0);
  return n - inflate;
}

double Clearance(const std::vector<Obstacle2D>& obstacles, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : obstacles) best = std::min(best, o.Distance(p));
  return best;
}

bool ReactiveParams::IsValid(std::string* error) const {
  if (!(influence_m > 0.0) || !(gain_m3_s2 >= 0.0) || !(max_accel_m_s2 > 0.0)) {
    if (error) *error = "reactive avoidance: influence and limit positive, gain non-negative";
    return false;
  }
  return true;
}

Eigen::Vector2d ReactiveAvoidance(const std::vector<Obstacle2D>& obstacles,
                                  const Eigen::Vector2d& p,
                                  const Eigen::Vector2d& v,
                                  const ReactiveParams& params) {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  for (const auto& o : obstacles) {
    Eigen::Vector2d away;
    const double d = std::max(o.Distance(p, &away), 0.05);
    if (d >= params.influence_m) continue;
    const double approaching = -v.dot(away);  // closing speed
    if (approaching <= 0.0 && d > 0.5) continue;
    const double push = params.gain_m3_s2 * (1.0 / d - 1.0 / params.influence_m) / (d * d);
    // Away from the obstacle and around it, on the side the vehicle is already on (to the
    // left of its motion if dead ahead): pushing straight back would only stall it.
    const double speed = v.norm();
    Eigen::Vector2d lateral = away;
    if (speed > 1e-6) lateral -= away.dot(v / speed) * (v / speed);
    if (lateral.norm() < 1e-3) lateral = speed > 1e-6 ? Eigen::Vector2d(-v.y(), v.x()) : away;
    a += push * (away + 2.0 * lateral.normalized());
  }
  const double n = a.norm();
  if (n > params.max_accel_m_s2) a *= params.max_accel_m_s2 / n;
  return a;
}

}  // namespace swarm::control
