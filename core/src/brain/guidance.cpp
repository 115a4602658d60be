// Path following for the agent's flight plan.
#include "swarm/brain/guidance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm::brain {

bool GuidanceParams::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!(accel_m_s2 > 0.0 && std::isfinite(accel_m_s2))) return fail("accel_m_s2 must be positive");
  if (!(corner_speed_m_s >= 0.0)) return fail("corner_speed_m_s must not be negative");
  if (!(max_lead_m > 0.0)) return fail("max_lead_m must be positive");
  if (!(turn_accel_m_s2 > 0.0 && std::isfinite(turn_accel_m_s2))) {
    return fail("turn_accel_m_s2 must be positive");
  }
  return true;
}

PathFollower::PathFollower(const GuidanceParams& params) : params_(params) {
  std::string error;
  if (!params_.IsValid(&error)) throw std::invalid_argument("guidance: " + error);
}

void PathFollower::Set(const Eigen::Vector3d& from_W, std::vector<Leg> legs) {
  legs_ = std::move(legs);
  leg_ = 0;
  p_ = from_W;
  start_W_ = from_W;
  speed_ = 0.0;
  // Legs of zero length would give no direction: drop them.
  std::vector<Leg> kept;
  Eigen::Vector3d at = from_W;
  for (const Leg& l : legs_) {
    if ((l.to_W - at).norm() < 1e-6) continue;
    kept.push_back(l);
    at = l.to_W;
  }
  legs_ = std::move(kept);
}

void PathFollower::Append(const std::vector<Leg>& legs) {
  if (Done()) {
    Set(p_, legs);
    return;
  }
  Eigen::Vector3d at = legs_.back().to_W;
  for (const Leg& l : legs) {
    if ((l.to_W - at).norm() < 1e-6) continue;
    legs_.push_back(l);
    at = l.to_W;
  }
}

types::Mode PathFollower::mode() const {
  if (legs_.empty()) return types::Mode::kIdle;
  return legs_[std::min(leg_, legs_.size() - 1)].mode;
}

double PathFollower::Remaining() const {
  if (Done()) return 0.0;
  double d = (legs_[leg_].to_W - p_).norm();
  for (size_t k = leg_ + 1; k < legs_.size(); ++k) d += (legs_[k].to_W - legs_[k - 1].to_W).norm();
  return d;
}

// At the end of a leg (held there, say), the way on is the next leg's.
Eigen::Vector3d PathFollower::Onward() const {
  for (size_t k = leg_; k < legs_.size(); ++k) {
    const Eigen::Vector3d d = legs_[k].to_W - p_;
    if (d.norm() > 1e-3) return d.normalized() * legs_[k].speed_m_s;
  }
  return Eigen::Vector3d::Zero();
}

// The start of leg k.
Eigen::Vector3d PathFollower::LegStart(size_t k) const {
  return k == 0 ? start_W_ : legs_[k - 1].to_W;
}

// The turn at the end of leg k: its angle, and the curvature of the curve its vertices sample
// (the angle over the shorter of the two legs), with the direction it turns towards.
PathFollower::Turn PathFollower::TurnAt(size_t k) const {
  Turn turn;
  if (k + 1 >= legs_.size()) return turn;
  const Eigen::Vector3d in = legs_[k].to_W - LegStart(k);
  const Eigen::Vector3d out = legs_[k + 1].to_W - legs_[k].to_W;
  const Eigen::Vector3d a = in.normalized(), b = out.normalized();
  turn.angle_rad = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
  const Eigen::Vector3d across = b - a.dot(b) * a;
  if (turn.angle_rad > 1e-9 && across.norm() > 1e-12) {
    turn.curvature_W = turn.angle_rad / std::min(in.norm(), out.norm()) * across.normalized();
  }
  return turn;
}

// The speed the reference may have when it reaches the end of leg k: through a corner sharper
// than 30 degrees the corner speed; through the gentle vertices of a sampled curve as fast as
// the lateral acceleration allows on the curve's radius.
double PathFollower::ExitSpeed(size_t k) const {
  if (k + 1 >= legs_.size()) return 0.0;
  const double next = std::min(legs_[k].speed_m_s, legs_[k + 1].speed_m_s);
  const Turn turn = TurnAt(k);
  if (turn.angle_rad > M_PI / 6.0) return std::min(next, params_.corner_speed_m_s);
  const double kappa = turn.curvature_W.norm();
  return kappa > 0.0 ? std::min(next, std::sqrt(params_.turn_accel_m_s2 / kappa)) : next;
}

control::FlatOutput PathFollower::Step(const Eigen::Vector3d& vehicle_p_W,
                                       double dt,
                                       double yaw_rad) {
  if (Done()) return Hold(yaw_rad);
  const double before = speed_;
  double budget = 0.0;  // distance to move this step
  {
    const Leg& l = legs_[leg_];
    const double d = (l.to_W - p_).norm();
    const double exit = ExitSpeed(leg_);
    // Brake so as to reach the exit speed at the leg's end.
    const double brake = std::sqrt(exit * exit + 2.0 * params_.accel_m_s2 * d);
    double target = std::min(l.speed_m_s, brake);
    // Waits for a vehicle that lags behind it along the way, not one the wind holds off to the
    // side (over its base at 400 m, one held 6 m downwind of a descent waited there until its
    // pack was spent: fuzz seed 1038); nor runs away from one blown far off.
    const Eigen::Vector3d lead = p_ - vehicle_p_W;
    const Eigen::Vector3d way = d > 1e-9 ? Eigen::Vector3d((l.to_W - p_) / d) : dir_;
    if (lead.dot(way) > params_.max_lead_m || lead.norm() > 3.0 * params_.max_lead_m) {
      target = 0.0;
    }
    if (target > speed_) {
      speed_ = std::min(target, speed_ + params_.accel_m_s2 * dt);
    } else {
      // The braking curve itself decelerates at accel; the margin absorbs the discretisation.
      speed_ = std::max(target, speed_ - 1.5 * params_.accel_m_s2 * dt);
    }
    budget = speed_ * dt;
  }
  // Move along the legs, passing vertices as needed.
  while (!Done() && budget > 0.0) {
    const Eigen::Vector3d to = legs_[leg_].to_W;
    const double d = (to - p_).norm();
    if (d > budget) {
      dir_ = (to - p_) / d;
      p_ += budget * dir_;
      budget = 0.0;
    } else {
      if (d > 1e-9) dir_ = (to - p_) / d;
      p_ = to;
      budget -= d;
      ++leg_;
      if (!Done()) speed_ = std::min(speed_, legs_[leg_].speed_m_s);
    }
  }
  // A leg that ends at rest finishes when the reference arrives.
  if (!Done() && (legs_[leg_].to_W - p_).norm() < 1e-6 && speed_ < 1e-6) ++leg_;
  control::FlatOutput sp;
  sp.p_W = p_;
  sp.v_W = Done() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(speed_ * dir_);
  // Along the path the change of speed; across it, on a sampled curve, the centripetal
  // acceleration of its radius.
  if (!Done()) {
    sp.a_W = (speed_ - before) / dt * dir_;
    const Turn turn = TurnAt(leg_);
    if (turn.angle_rad <= M_PI / 6.0) sp.a_W += speed_ * speed_ * turn.curvature_W;
  }
  sp.yaw_rad = yaw_rad;
  return sp;
}

control::FlatOutput PathFollower::Hold(double yaw_rad) const {
  control::FlatOutput sp;
  sp.p_W = p_;
  sp.yaw_rad = yaw_rad;
  return sp;
}

double MaxTerrainAlong(const physics::Terrain& terrain,
                       const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b,
                       double step_m) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / step_m)));
  double top = -1e9;
  for (int i = 0; i <= n; ++i) top = std::max(top, terrain.Height(a + (b - a) * (i / double(n))));
  return top;
}

Eigen::Vector3d StepTowards(const Eigen::Vector3d& ref_W,
                            const Eigen::Vector2d& target_W,
                            double level_m,
                            const Eigen::Vector3d& vehicle_W,
                            double dt_s,
                            const JoinLimits& limits) {
  Eigen::Vector3d out = ref_W;
  // Vertically: at once up to the level (within the climb lead), down at the descent rate.
  if (level_m > out.z()) {
    out.z() = std::min(level_m, std::max(out.z(), vehicle_W.z() + limits.climb_lead_m));
  } else {
    out.z() = std::max(level_m, out.z() - limits.descent_m_s * dt_s);
  }
  // Across: not while the vehicle is still well below the level.
  if (vehicle_W.z() >= level_m - limits.climb_first_m) {
    const Eigen::Vector2d d = target_W - out.head<2>();
    const double step = limits.speed_m_s * dt_s;
    out.head<2>() =
        d.norm() <= step ? target_W : Eigen::Vector2d(out.head<2>() + step * d.normalized());
  }
  const Eigen::Vector2d lead = out.head<2>() - vehicle_W.head<2>();
  if (lead.norm() > limits.max_lead_m) {
    out.head<2>() = vehicle_W.head<2>() + limits.max_lead_m * lead.normalized();
  }
  return out;
}

double MaxTerrain(const physics::Terrain& terrain, const planning::Polygon& area, double step_m) {
  const auto [lo, hi] = planning::Bounds(area);
  const int nx = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / step_m)));
  const int ny = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / step_m)));
  double top = -1e9;
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      const Eigen::Vector2d p(lo.x() + (hi.x() - lo.x()) * i / nx,
                              lo.y() + (hi.y() - lo.y()) * j / ny);
      top = std::max(top, terrain.Height(p));
    }
  }
  return top;
}

double OnLattice(const LevelLattice& lattice, double level_m) {
  if (!(lattice.period_m > 0.0)) return level_m;  // any level, its offset no floor
  return AtOrAbove(lattice, std::max(level_m, lattice.offset_m));
}

double AtOrAbove(const LevelLattice& lattice, double level_m) {
  if (!(lattice.period_m > 0.0)) return level_m;
  const double k = std::ceil((level_m - lattice.offset_m) / lattice.period_m - 1e-9);
  return lattice.offset_m + k * lattice.period_m;
}

std::vector<Leg> TransitLegs(const physics::Terrain& terrain,
                             const Eigen::Vector3d& from_W,
                             const Eigen::Vector3d& to_W,
                             double clearance_m,
                             double speed_m_s,
                             double vertical_speed_m_s,
                             types::Mode mode,
                             const LevelLattice& lattice) {
  const double clear =
      MaxTerrainAlong(terrain, from_W.head<2>(), to_W.head<2>(), 5.0) + clearance_m;
  double level = std::max({from_W.z(), to_W.z(), clear});
  std::vector<Leg> out;
  const double d = (to_W - from_W).head<2>().norm();
  const double climb = level - from_W.z();
  // In the air over open ground (nothing on the way higher than 5 m above the start's
  // ground) the climb is flown on the way: straight up 10 m, or as far as the slope a leg can
  // fly needs, then a diagonal. From the ground it is flown straight up to the level first:
  // agents leaving a row of bases on crossing diagonals climbed through each other's heights
  // (1.1 m apart); at its own level each crosses the others a layer apart.
  const double start_ground = terrain.Height(from_W.head<2>());
  const bool open_ground =
      MaxTerrainAlong(terrain, from_W.head<2>(), to_W.head<2>(), 5.0) <= start_ground + 5.0;
  const bool departing = from_W.z() - start_ground < kDepartureHeightM;
  if (departing) level = OnLattice(lattice, level);
  if (open_ground && !departing && to_W.z() >= from_W.z() && d > 1.0) {
    const double slope = vertical_speed_m_s / speed_m_s;
    const double rise = to_W.z() - from_W.z();
    const double first = std::min(rise, std::max(10.0, rise - d * slope));
    out.push_back(
        {Eigen::Vector3d(from_W.x(), from_W.y(), from_W.z() + first), vertical_speed_m_s, mode});
    out.push_back({to_W, speed_m_s, mode});
    return out;
  }
  if (climb > 0.0) {
    out.push_back({Eigen::Vector3d(from_W.x(), from_W.y(), level), vertical_speed_m_s, mode});
  }
  out.push_back({Eigen::Vector3d(to_W.x(), to_W.y(), level), speed_m_s, mode});
  out.push_back({to_W, vertical_speed_m_s, mode});
  return out;
}

}  // namespace swarm::brain
