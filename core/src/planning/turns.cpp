// Dubins paths and sweeps joined by turns of a radius: see turns.hpp.
#include "swarm/planning/turns.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <Eigen/Geometry>

namespace swarm::planning {
namespace {

double Mod2Pi(double a) {
  const double m = std::fmod(a, 2.0 * M_PI);
  return m < 0.0 ? m + 2.0 * M_PI : m;
}

// One word's (t, p, q) in units of the radius, for the normalised problem: start at the origin
// heading alpha, end at (d, 0) heading beta. None when the word cannot join them.
struct Word {
  std::array<char, 3> letters;
  std::optional<std::array<double, 3>> tpq;
};

std::optional<std::array<double, 3>> StraightWord(
    bool left_first, bool left_last, double a, double b, double d) {
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double cab = std::cos(a - b);
  if (left_first == left_last) {  // LSL or RSR
    const double sign = left_first ? 1.0 : -1.0;
    const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * sign * (sa - sb);
    if (p2 < 0.0) return std::nullopt;
    const double tmp = std::atan2(sign * (cb - ca), d + sign * (sa - sb));
    return std::array<double, 3>{Mod2Pi(sign * (tmp - a)), std::sqrt(p2), Mod2Pi(sign * (b - tmp))};
  }
  if (left_first) {  // LSR
    const double p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
    if (p2 < 0.0) return std::nullopt;
    const double p = std::sqrt(p2);
    const double tmp = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
    return std::array<double, 3>{Mod2Pi(tmp - a), p, Mod2Pi(tmp - Mod2Pi(b))};
  }
  // RSL
  const double p2 = -2.0 + d * d + 2.0 * cab - 2.0 * d * (sa + sb);
  if (p2 < 0.0) return std::nullopt;
  const double p = std::sqrt(p2);
  const double tmp = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
  return std::array<double, 3>{Mod2Pi(a - tmp), p, Mod2Pi(b - tmp)};
}

std::optional<std::array<double, 3>> CurvedWord(bool left_first, double a, double b, double d) {
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double sign = left_first ? -1.0 : 1.0;  // RLR: +, LRL: -
  const double c = (6.0 - d * d + 2.0 * std::cos(a - b) + 2.0 * d * sign * (sa - sb)) / 8.0;
  if (std::abs(c) > 1.0) return std::nullopt;
  const double p = Mod2Pi(2.0 * M_PI - std::acos(c));
  if (!left_first) {
    const double t = Mod2Pi(a - std::atan2(ca - cb, d - sa + sb) + 0.5 * p);
    return std::array<double, 3>{t, p, Mod2Pi(a - b - t + p)};
  }
  const double t = Mod2Pi(-a - std::atan2(ca - cb, d + sa - sb) + 0.5 * p);
  return std::array<double, 3>{t, p, Mod2Pi(Mod2Pi(b) - a - t + p)};
}

// Along one piece of a word from `at`, `s` metres.
Pose2 Advance(const Pose2& at, char letter, double s, double r) {
  const double h = at.heading_rad;
  if (letter == 'S') return {at.p_W + s * Eigen::Vector2d(std::cos(h), std::sin(h)), h};
  const double turn = (letter == 'L' ? 1.0 : -1.0) * s / r;
  const Eigen::Vector2d to_centre =
      (letter == 'L' ? 1.0 : -1.0) * r * Eigen::Vector2d(-std::sin(h), std::cos(h));
  const Eigen::Vector2d c = at.p_W + to_centre;
  const Eigen::Rotation2Dd rot(turn);
  return {c + rot * (-to_centre), h + turn};
}

}  // namespace

DubinsPath ShortestDubins(const Pose2& from, const Pose2& to, double radius_m) {
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    throw std::invalid_argument("dubins: radius_m must be positive and finite");
  }
  const Eigen::Vector2d delta = to.p_W - from.p_W;
  const double d = delta.norm() / radius_m;
  const double phi = d > 0.0 ? std::atan2(delta.y(), delta.x()) : 0.0;
  const double a = Mod2Pi(from.heading_rad - phi), b = Mod2Pi(to.heading_rad - phi);
  const Word words[] = {
      {{'L', 'S', 'L'}, StraightWord(true, true, a, b, d)},
      {{'R', 'S', 'R'}, StraightWord(false, false, a, b, d)},
      {{'L', 'S', 'R'}, StraightWord(true, false, a, b, d)},
      {{'R', 'S', 'L'}, StraightWord(false, true, a, b, d)},
      {{'R', 'L', 'R'}, CurvedWord(false, a, b, d)},
      {{'L', 'R', 'L'}, CurvedWord(true, a, b, d)},
  };
  DubinsPath best;
  best.radius_m = radius_m;
  double shortest = std::numeric_limits<double>::infinity();
  for (const Word& w : words) {
    if (!w.tpq) continue;
    const double total = (*w.tpq)[0] + (*w.tpq)[1] + (*w.tpq)[2];
    if (total >= shortest) continue;
    shortest = total;
    best.word = w.letters;
    for (int k = 0; k < 3; ++k) best.length_m[k] = (*w.tpq)[k] * radius_m;
  }
  return best;
}

Pose2 DubinsPoseAt(const Pose2& from, const DubinsPath& path, double s_m) {
  Pose2 at = from;
  double left = std::max(0.0, s_m);
  for (int k = 0; k < 3 && left > 0.0; ++k) {
    const double s = std::min(left, path.length_m[k]);
    at = Advance(at, path.word[k], s, path.radius_m);
    left -= s;
  }
  return at;
}

Path SampleDubins(const Pose2& from, const DubinsPath& path, double max_turn_rad) {
  Path out = {from.p_W};
  Pose2 at = from;
  for (int k = 0; k < 3; ++k) {
    const double len = path.length_m[k];
    if (len <= 1e-9) continue;
    const int n =
        path.word[k] == 'S'
            ? 1
            : std::max(1, static_cast<int>(std::ceil(len / path.radius_m / max_turn_rad - 1e-9)));
    for (int i = 1; i <= n; ++i) {
      out.push_back(Advance(at, path.word[k], len * i / n, path.radius_m).p_W);
    }
    at = Advance(at, path.word[k], len, path.radius_m);
  }
  return out;
}

bool TurnParams::IsValid(std::string* error) const {
  if (!(radius_m >= 0.0) || !std::isfinite(radius_m)) {
    if (error) *error = "turn radius_m must be finite and not negative";
    return false;
  }
  if (!(overrun_m >= 0.0) || !std::isfinite(overrun_m)) {
    if (error) *error = "turn overrun_m must be finite and not negative";
    return false;
  }
  if (!(max_turn_rad > 0.0 && max_turn_rad <= M_PI / 2.0)) {
    if (error) *error = "turn max_turn_rad must be in (0, pi/2]";
    return false;
  }
  return true;
}

Path JoinTracks(const Path& sweep, const TurnParams& params) {
  std::string error;
  if (!params.IsValid(&error)) throw std::invalid_argument("turns: " + error);
  if (params.radius_m == 0.0 || sweep.size() < 4) return sweep;
  auto dir = [&](size_t k) {
    return Eigen::Vector2d(sweep[2 * k + 1] - sweep[2 * k]).normalized();
  };
  auto heading = [&](size_t k) { return std::atan2(dir(k).y(), dir(k).x()); };
  Path out = {sweep[0]};
  const size_t tracks = sweep.size() / 2;
  for (size_t k = 0; k + 1 < tracks; ++k) {
    const Eigen::Vector2d end = sweep[2 * k + 1], next = sweep[2 * k + 2];
    // Pieces of one line (a track the area's edge interrupts) are joined straight.
    if (dir(k).dot(dir(k + 1)) > 1.0 - 1e-9 && (next - end).dot(dir(k)) >= 0.0 &&
        std::abs(Eigen::Vector2d(-dir(k).y(), dir(k).x()).dot(next - end)) < 1e-6) {
      out.push_back(end);
      out.push_back(next);
      continue;
    }
    const Pose2 from{end + params.overrun_m * dir(k), heading(k)};
    const Pose2 to{next - params.overrun_m * dir(k + 1), heading(k + 1)};
    const Path turn =
        SampleDubins(from, ShortestDubins(from, to, params.radius_m), params.max_turn_rad);
    out.insert(out.end(), turn.begin(), turn.end());
  }
  out.push_back(sweep[2 * tracks - 1]);
  if (sweep.size() % 2 == 1) out.push_back(sweep.back());
  return out;
}

Path FilletCorners(const Path& path, const TurnParams& params) {
  std::string error;
  if (!params.IsValid(&error)) throw std::invalid_argument("turns: " + error);
  if (params.radius_m == 0.0 || path.size() < 3) return path;
  Path out = {path.front()};
  for (size_t k = 1; k + 1 < path.size(); ++k) {
    const Eigen::Vector2d in = path[k] - path[k - 1], on = path[k + 1] - path[k];
    const double a = in.norm(), b = on.norm();
    const double turn =
        a > 0.0 && b > 0.0 ? std::atan2(in.x() * on.y() - in.y() * on.x(), in.dot(on)) : 0.0;
    if (std::abs(turn) < 1e-6) {
      out.push_back(path[k]);
      continue;
    }
    // Half of each leg at most, so that the arcs of a leg's two ends never overlap.
    const double tangent =
        std::min(params.radius_m * std::tan(0.5 * std::abs(turn)), 0.5 * std::min(a, b));
    const double radius = tangent / std::tan(0.5 * std::abs(turn));
    const Eigen::Vector2d d_in = in / a;
    const double heading_in = std::atan2(d_in.y(), d_in.x());
    const Pose2 start{path[k] - tangent * d_in, heading_in};
    const char side = turn > 0.0 ? 'L' : 'R';
    DubinsPath arc;
    arc.word = {side, 'S', 'S'};
    arc.length_m = {radius * std::abs(turn), 0.0, 0.0};
    arc.radius_m = radius;
    const Path sampled = SampleDubins(start, arc, params.max_turn_rad);
    out.insert(out.end(), sampled.begin(), sampled.end());
  }
  out.push_back(path.back());
  return out;
}

}  // namespace swarm::planning
