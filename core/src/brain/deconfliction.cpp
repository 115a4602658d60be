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

namespace {

struct Window {
  bool conflict = false;
  double t1 = 0.0, t2 = 0.0;
};

// When, within the horizon, the two are closer than protect_h_m across, their relative motion
// taken as straight: |dp + t dv| < R for t in (t1, t2).
Window ConflictWindow(const Eigen::Vector3d& p_W,
                      const Eigen::Vector3d& v_W,
                      const Traffic& o,
                      const DeconflictionParams& params) {
  const Eigen::Vector2d dp = (o.p_W - p_W).head<2>();
  const Eigen::Vector2d dv = (o.v_W - v_W).head<2>();
  const double a = dv.squaredNorm(), b = 2.0 * dp.dot(dv);
  const double c = dp.squaredNorm() - params.protect_h_m * params.protect_h_m;
  Window w;
  w.t2 = params.horizon_s;
  if (a < 1e-9) {
    w.conflict = c < 0.0;  // no relative motion across: in conflict only if close now
    return w;
  }
  const double disc = b * b - 4.0 * a * c;
  if (disc <= 0.0) return w;
  w.t1 = std::max(0.0, (-b - std::sqrt(disc)) / (2.0 * a));
  w.t2 = std::min(w.t2, (-b + std::sqrt(disc)) / (2.0 * a));
  w.conflict = w.t1 <= w.t2;
  return w;
}

}  // namespace

double ClimbToClear(const Eigen::Vector3d& p_W,
                    const Eigen::Vector3d& v_W,
                    int rank,
                    const std::vector<Traffic>& traffic,
                    const DeconflictionParams& params,
                    double climbed_m) {
  double climb = 0.0;
  // How far a climb may go under traffic staying above through its conflict with this one
  // (a landing one coming down, whatever its rank): a rescuer giving way upwards to one agent
  // climbed into another descending onto its base, and passed 1.6 m from it.
  double ceiling = params.max_climb_m;
  for (const auto& o : traffic) {
    const Window w = ConflictWindow(p_W, v_W, o, params);
    if (!w.conflict) continue;
    double room = 1e18;
    for (const double t : {w.t1, w.t2}) {
      const double below = p_W.z() - o.p_W.z() + t * (v_W.z() - o.v_W.z());
      room = std::min(room, -below - params.enough_v_m);
    }
    // A layer or more above this one as it flies now (the climb so far included): stay under
    // it. (Closer, the climb over it is decided below.)
    if (o.p_W.z() - (p_W.z() + climbed_m) >= params.enough_v_m) {
      ceiling = std::min(ceiling, std::max(0.0, room));
    }
  }
  for (const auto& o : traffic) {
    if (o.rank >= rank) continue;  // that one gives way to this one, or is this one
    const Window w = ConflictWindow(p_W, v_W, o, params);
    if (!w.conflict) continue;
    const double t1 = w.t1, t2 = w.t2;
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
  return std::clamp(std::min(climb, ceiling), 0.0, params.max_climb_m);
}

}  // namespace swarm::brain
