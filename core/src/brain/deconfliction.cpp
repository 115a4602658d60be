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
  if (!(aside_m >= 0.0 && aside_speed_m_s > 0.0)) {
    return fail("deconfliction aside_m must not be negative and aside_speed_m_s must be positive");
  }
  return true;
}

std::vector<Motion> Ways(const Traffic& o) {
  std::vector<Motion> ways{{o.p_W, o.v_W}};
  if (o.onward) {
    ways.push_back(*o.onward);
    ways.push_back({o.onward->p_W + o.onward_age_s * o.onward->v_W, o.onward->v_W});
  }
  return ways;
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
                      const Motion& o,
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

namespace {

// How far a give-way climb of one flying `me` may go under traffic staying above it through
// their conflict (a landing one coming down, whatever its rank): a rescuer giving way upwards
// to one agent climbed into another descending onto its base, and passed 1.6 m from it.
// Each way the traffic may fly is looked at (Ways: a hover about to set off: one climbing for
// traffic below it rose into the level of one setting off over it, 3.8 m).
double Ceiling(const Motion& me,
               const std::vector<Traffic>& traffic,
               const DeconflictionParams& params,
               double climbed_m) {
  double ceiling = params.max_climb_m;
  for (const auto& o : traffic) {
    for (const Motion& m : Ways(o)) {
      const Window w = ConflictWindow(me.p_W, me.v_W, m, params);
      if (!w.conflict) continue;
      double room = 1e18;
      for (const double t : {w.t1, w.t2}) {
        const double below = me.p_W.z() - m.p_W.z() + t * (me.v_W.z() - m.v_W.z());
        room = std::min(room, -below - params.enough_v_m);
      }
      // A layer or more above this one as it flies now (the climb so far included): stay
      // under it. (Closer, the climb over it is decided in Need.)
      if (m.p_W.z() - (me.p_W.z() + climbed_m) >= params.enough_v_m) {
        ceiling = std::min(ceiling, std::max(0.0, room));
      }
    }
  }
  return ceiling;
}

struct Need {
  double climb = 0.0;  ///< to keep protect_v_m over every lower rank passing close
  double ahead = 0.0;  ///< of that, for conflicts that have not begun
};

// The climb over the lower-ranked traffic one flying `me` must give way to.
Need NeedOver(const Motion& me,
              int rank,
              const std::vector<Traffic>& traffic,
              const DeconflictionParams& params,
              double climbed_m) {
  Need n;
  for (const auto& o : traffic) {
    if (o.rank >= rank) continue;  // that one gives way to this one, or is this one
    const Window w = ConflictWindow(me.p_W, me.v_W, {o.p_W, o.v_W}, params);
    if (!w.conflict) continue;
    const double t1 = w.t1, t2 = w.t2;
    // protect_v_m above that peer through the whole time: the gap changes linearly, so its
    // ends are the worst.
    double need = 0.0;
    bool close = false, over = true;
    for (const double t : {t1, t2}) {
      const double below = me.p_W.z() - o.p_W.z() + t * (me.v_W.z() - o.v_W.z());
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
    // Already in the conflict (t1 = 0) is no exception: a searcher climbing out of its base
    // under one crossing over it added the climb to its own and passed 3.4 m under it.
    const bool under = o.p_W.z() > me.p_W.z() + climbed_m;
    if (under && t1 > 0.0 && need - climbed_m > params.climb_rate_m_s * t1) continue;
    if (close) n.climb = std::max(n.climb, need);
    if (close && t1 > 0.0) n.ahead = std::max(n.ahead, need);
  }
  return n;
}

}  // namespace

double ClimbToClear(const std::vector<Motion>& own,
                    int rank,
                    const std::vector<Traffic>& traffic,
                    const DeconflictionParams& params,
                    double climbed_m,
                    bool* blocked) {
  double climb = 0.0, ahead = 0.0, ceiling = params.max_climb_m;
  for (const Motion& me : own) {
    ceiling = std::min(ceiling, Ceiling(me, traffic, params, climbed_m));
    const Need n = NeedOver(me, rank, traffic, params, climbed_m);
    climb = std::max(climb, n.climb);
    ahead = std::max(ahead, n.ahead);
  }
  if (blocked) *blocked = ahead > ceiling + 1e-6;
  return std::clamp(std::min(climb, ceiling), 0.0, params.max_climb_m);
}

double ClimbToClear(const Eigen::Vector3d& p_W,
                    const Eigen::Vector3d& v_W,
                    int rank,
                    const std::vector<Traffic>& traffic,
                    const DeconflictionParams& params,
                    double climbed_m,
                    bool* blocked) {
  return ClimbToClear({Motion{p_W, v_W}}, rank, traffic, params, climbed_m, blocked);
}

namespace {

// Whether the gap to `o`'s level, `gap` now and changing at `rate`, closes to under `within_m`
// or crosses while the two pass within protect_h_m.
bool ClosesIn(const Eigen::Vector3d& p_W,
              const Eigen::Vector3d& v_W,
              const Motion& o,
              double gap,
              double rate,
              const DeconflictionParams& params,
              double within_m) {
  const Window w = ConflictWindow(p_W, v_W, o, params);
  if (!w.conflict) return false;
  const double g1 = gap + w.t1 * rate, g2 = gap + w.t2 * rate;
  const bool crosses = g1 * g2 <= 0.0 || g1 * gap <= 0.0;
  return crosses || std::min(std::abs(g1), std::abs(g2)) < within_m;
}

}  // namespace

bool HoldForTraffic(const Eigen::Vector3d& p_W,
                    const Eigen::Vector3d& onward_W,
                    int rank,
                    const std::vector<Traffic>& traffic,
                    const DeconflictionParams& params,
                    double climbed_m,
                    bool from_rest) {
  constexpr double kVerticalMS = 0.5;  // slower than this up or down is flying level
  const bool level = std::abs(onward_W.z()) < kVerticalMS;
  const double z = p_W.z() + climbed_m;
  // Whether `o`, any way it may fly (Ways), comes within `within_m` of this one's level
  // (or across it) as it passes this one flying on at `v`.
  auto closes = [&](const Traffic& o, const Eigen::Vector3d& v, double within_m) {
    for (const Motion& m : Ways(o)) {
      if (ClosesIn(p_W, v, m, z - m.p_W.z(), v.z() - m.v_W.z(), params, within_m)) return true;
    }
    return false;
  };
  bool towards = false, here_clear = true;
  for (const auto& o : traffic) {
    const double gap = z - o.p_W.z();  // over it (> 0) or under it
    // Its own climb or descent towards a lower-ranked peer's level: waited out, where waiting
    // keeps enough_v_m from every lower-ranked peer passing (held in the level of another
    // crossing its base, a searcher climbing out waited there for one crossing above, and was
    // passed 3.4 m away by the one below: fuzz seed 415).
    if (o.rank < rank) {
      const double protect = params.protect_v_m;
      towards = towards || (!level && gap * onward_W.z() < 0.0 && closes(o, onward_W, protect));
      here_clear = here_clear && !closes(o, Eigen::Vector3d::Zero(), params.enough_v_m);
    }
    // Setting off from rest across the way of a peer of any rank climbing (descending) towards
    // its level, as it flies (not as its plan would: that one may be waiting for this). Level
    // or not: a rescuer setting off on a shallow descent along a row of bases passed under one
    // coming down onto its base faster (fuzz seed 2004: 4.1 m).
    const bool across = from_rest && std::abs(o.v_W.z()) >= kVerticalMS && gap * o.v_W.z() > 0.0;
    // Setting off down (up) onto a peer of any rank under (over) it, there already and holding
    // its level: the one there stands aside first (StandAside) or goes on its way. A searcher
    // over its base came down onto a rescuer climbing out from a collection on that base (fuzz
    // seed 3004: 1.6 m). (One still to come across is not waited for: waiting in its level is
    // worse than going on down out of it.)
    const bool onto = from_rest && !level && gap * onward_W.z() < 0.0 &&
                      std::abs(o.v_W.z()) < kVerticalMS &&
                      (o.p_W - p_W).head<2>().norm() < params.protect_h_m;
    const double closing = onward_W.z() - o.v_W.z();
    if ((across || onto) &&
        ClosesIn(p_W, onward_W, {o.p_W, o.v_W}, gap, closing, params, params.protect_v_m)) {
      return true;
    }
  }
  return towards && here_clear;
}

Eigen::Vector2d StandAside(const Eigen::Vector3d& p_W,
                           const Eigen::Vector3d& onward_W,
                           int rank,
                           const std::vector<Traffic>& traffic,
                           const DeconflictionParams& params,
                           double climbed_m) {
  constexpr double kInPlaceMS = 1.0;  // slower than this across is climbing or holding in place
  Eigen::Vector2d aside = Eigen::Vector2d::Zero();
  if (onward_W.head<2>().norm() >= kInPlaceMS) return aside;  // leaving the column anyway
  const Eigen::Vector3d column(0.0, 0.0, onward_W.z());
  const double z = p_W.z() + climbed_m;
  const double clear = params.protect_h_m + params.aside_m;
  for (const auto& o : traffic) {
    if (o.rank >= rank || o.p_W.z() <= z) continue;  // it stands aside, or is topped by a climb
    const Eigen::Vector2d off = (p_W - o.p_W).head<2>();
    if (off.norm() >= params.protect_h_m) continue;
    bool in_place = true, closes = false;
    for (const Motion& m : Ways(o)) {
      in_place = in_place && m.v_W.head<2>().norm() < kInPlaceMS;
      closes = closes || ClosesIn(p_W, column, m, z - m.p_W.z(), column.z() - m.v_W.z(), params,
                                  params.protect_v_m);
    }
    if (!in_place || !closes) continue;
    const double turn = 2.399963 * rank;  // the golden angle: no two ranks the same way
    const Eigen::Vector2d away =
        off.norm() > 0.5 ? off.normalized() : Eigen::Vector2d(std::cos(turn), std::sin(turn));
    const Eigen::Vector2d want = o.p_W.head<2>() + clear * away - p_W.head<2>();
    if (want.norm() > aside.norm()) aside = want;
  }
  return aside;
}

}  // namespace swarm::brain
