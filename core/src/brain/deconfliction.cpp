// Vertical conflict resolution.
#include "swarm/brain/deconfliction.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::brain {

bool DeconflictionParams::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!(horizon_s > 0.0)) return fail("deconfliction horizon_s must be positive");
  if (!(protect_h_m > 0.0 && protect_v_m > 0.0)) {
    return fail("deconfliction protect_h_m and protect_v_m must be positive");
  }
  if (!(enough_v_m >= 0.0 && enough_v_m <= protect_v_m)) {
    return fail("deconfliction enough_v_m must be in [0, protect_v_m]");
  }
  if (!(max_age_s > 0.0 && max_climb_m >= 0.0)) {
    return fail("deconfliction max_age_s must be positive and max_climb_m not negative");
  }
  if (!(climb_rate_m_s > 0.0)) return fail("deconfliction climb_rate_m_s must be positive");
  return true;
}

double ClimbToClear(const Eigen::Vector3d& p_W,
                    const Eigen::Vector3d& v_W,
                    int rank,
                    const std::vector<Traffic>& traffic,
                    const DeconflictionParams& params,
                    double climbed_m) {
  double climb = 0.0;
  for (const auto& o : traffic) {
    if (o.rank >= rank) continue;  // that one gives way to this one, or is this one
    // When, within the horizon, the two are closer than protect_h_m across, their relative
    // motion taken as straight: |dp + t dv| < R for t in (t1, t2).
    const Eigen::Vector2d dp = (o.p_W - p_W).head<2>();
    const Eigen::Vector2d dv = (o.v_W - v_W).head<2>();
    const double a = dv.squaredNorm(), b = 2.0 * dp.dot(dv);
    const double c = dp.squaredNorm() - params.protect_h_m * params.protect_h_m;
    double t1 = 0.0, t2 = params.horizon_s;
    if (a < 1e-9) {
      if (c >= 0.0) continue;  // no relative motion across, and not close
    } else {
      const double disc = b * b - 4.0 * a * c;
      if (disc <= 0.0) continue;
      t1 = std::max(t1, (-b - std::sqrt(disc)) / (2.0 * a));
      t2 = std::min(t2, (-b + std::sqrt(disc)) / (2.0 * a));
      if (t1 > t2) continue;
    }
    // protect_v_m above that peer through the whole time: the gap changes linearly, so its
    // ends are the worst.
    double need = 0.0;
    bool close = false, over = true;
    for (const double t : {t1, t2}) {
      const double below = p_W.z() - o.p_W.z() + t * (v_W.z() - o.v_W.z());  // its gap under us
      close = close || below < params.enough_v_m;
      over = over && -(below + climbed_m) >= params.enough_v_m;
      need = std::max(need, params.protect_v_m - below);
    }
    // It stays enough_v_m above through the conflict: a layer apart already, and a climb would
    // cross its level (a rescuer a layer under a searcher's level, head on, climbed through it
    // and passed 2.8 m from it).
    if (over) continue;
    // Under it now (with the climb flown so far), the conflict still ahead, and no way to be
    // above it by the time it begins: climbing would cross its level as it passes. Keeping to
    // the plan is no worse. Above it thanks to the climb, the climb is held however far the
    // plan goes down under the peer (a landing agent let go of its climb over its base as one
    // crossed over, its plan already under that one, and came down onto it: 4.5 m).
    const bool under = o.p_W.z() > p_W.z() + climbed_m;
    if (under && t1 > 0.0 && need - climbed_m > params.climb_rate_m_s * t1) continue;
    if (close) climb = std::max(climb, need);
  }
  return std::clamp(climb, 0.0, params.max_climb_m);
}

}  // namespace swarm::brain
