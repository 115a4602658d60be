// IAMSAR pattern generators.
#include "swarm/planning/patterns.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::planning {
namespace {

Eigen::Vector2d Dir(double heading) { return {std::cos(heading), std::sin(heading)}; }

// Joins the clipped pieces of a path in order (the gaps between pieces are flown straight).
Path Clip(const Polygon& area, const Path& path) {
  Path out;
  for (const auto& piece : ClipPolyline(area, path)) {
    for (const auto& p : piece) {
      if (out.empty() || (out.back() - p).norm() > 1e-9) out.push_back(p);
    }
  }
  return out;
}

// Heading of the long axis of the area's bounding box.
double LongAxis(const Polygon& area) {
  const auto [lo, hi] = Bounds(area);
  return (hi.x() - lo.x()) >= (hi.y() - lo.y()) ? 0.0 : M_PI / 2.0;
}

}  // namespace

double PathLength(const Path& p) {
  double l = 0.0;
  for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

Path BoustrophedonSweep(const Polygon& area,
                        double S,
                        double heading,
                        const Eigen::Vector2d& start) {
  const Eigen::Vector2d u = Dir(heading);  // along the legs
  const Eigen::Vector2d n(-u.y(), u.x());  // across them
  double lo_n = 1e300, hi_n = -1e300, lo_u = 1e300, hi_u = -1e300;
  for (const auto& v : area) {
    lo_n = std::min(lo_n, v.dot(n));
    hi_n = std::max(hi_n, v.dot(n));
    lo_u = std::min(lo_u, v.dot(u));
    hi_u = std::max(hi_u, v.dot(u));
  }
  // Start from the side and end nearest the commence search point.
  const bool from_low_n = std::abs(start.dot(n) - lo_n) <= std::abs(start.dot(n) - hi_n);
  bool forward = std::abs(start.dot(u) - lo_u) <= std::abs(start.dot(u) - hi_u);
  const int legs = std::max(1, static_cast<int>(std::ceil((hi_n - lo_n) / S - 1e-9)));
  Path out;
  for (int k = 0; k < legs; ++k) {
    // Legs S/2 inside the side, S apart; the last one no farther than S/2 from the far side.
    const double off = std::min(lo_n + S * (k + 0.5), hi_n - 0.5 * std::min(S, hi_n - lo_n));
    const double c = from_low_n ? off : lo_n + hi_n - off;
    const Eigen::Vector2d a = c * n + (lo_u - 1.0) * u, b = c * n + (hi_u + 1.0) * u;
    auto pieces = ClipSegment(area, a, b);
    // Legs end S/2 inside the area's edge too (the sensor sees the last S/2).
    for (auto& seg : pieces) {
      const double len = (seg.second - seg.first).norm();
      if (len > S) {
        const Eigen::Vector2d d = (seg.second - seg.first) / len;
        seg.first += 0.5 * S * d;
        seg.second -= 0.5 * S * d;
      }
    }
    if (!forward) {
      std::reverse(pieces.begin(), pieces.end());
      for (auto& s : pieces) std::swap(s.first, s.second);
    }
    for (const auto& s : pieces) {
      out.push_back(s.first);
      out.push_back(s.second);
    }
    forward = !forward;
  }
  return out;
}

Path ParallelTrack(const Polygon& area, double S, const Eigen::Vector2d& start) {
  return BoustrophedonSweep(area, S, LongAxis(area), start);
}

Path CreepingLine(const Polygon& area, double S, const Eigen::Vector2d& start) {
  return BoustrophedonSweep(area, S, LongAxis(area) + M_PI / 2.0, start);
}

namespace {

// The expanding square's legs from the datum, up to the first wholly outside the area (then
// the area is covered) or, `within`, up to the first not wholly inside it; unclipped.
Path SquareLegs(const Polygon& area,
                const Eigen::Vector2d& datum,
                double S,
                double heading,
                int max_legs,
                bool within) {
  Path raw = {datum};
  Eigen::Vector2d p = datum;
  double h = heading;
  for (int leg = 1; leg <= max_legs; ++leg) {
    const double len = S * ((leg + 1) / 2);  // S, S, 2S, 2S, 3S, ...
    const Eigen::Vector2d next = p + len * Dir(h);
    const auto inside = ClipSegment(area, p, next);
    if (within && (inside.size() != 1 ||
                   (inside.front().second - inside.front().first).norm() < len - 1e-6)) {
      break;
    }
    raw.push_back(next);
    // Once a whole leg is outside, every later (longer) leg is too: the area is covered.
    if (inside.empty() && !Contains(area, p)) break;
    p = next;
    h += M_PI / 2.0;  // always turn left
  }
  return raw;
}

}  // namespace

Path ExpandingSquare(
    const Polygon& area, const Eigen::Vector2d& datum, double S, double heading, int max_legs) {
  return Clip(area, SquareLegs(area, datum, S, heading, max_legs, false));
}

Path ExpandingSquareWithin(
    const Polygon& area, const Eigen::Vector2d& datum, double S, double heading, int max_legs) {
  if (!Contains(area, datum)) return {};
  Path legs = SquareLegs(area, datum, S, heading, max_legs, true);
  if (legs.size() < 2) return {};
  return legs;
}

Path SectorSearch(
    const Polygon& area, const Eigen::Vector2d& datum, double R, double heading, bool repeat) {
  Path raw = {datum};
  auto triangles = [&](double h0) {
    double h = h0;
    Eigen::Vector2d p = datum;
    for (int leg = 0; leg < 9; ++leg) {  // three triangles of three legs
      p += R * Dir(h);
      raw.push_back(p);
      h -= 2.0 * M_PI / 3.0;  // 120 degrees to the right
    }
  };
  triangles(heading);
  if (repeat) triangles(heading - M_PI / 6.0);
  return Clip(area, raw);
}

Path TrackLine(const Polygon& area, const Path& route, double S) {
  Path raw = route;
  // Return leg: the route reversed, offset S to the right of the outbound direction.
  for (size_t i = route.size(); i-- > 0;) {
    const Eigen::Vector2d d = i + 1 < route.size() ? Eigen::Vector2d(route[i + 1] - route[i])
                                                   : Eigen::Vector2d(route[i] - route[i - 1]);
    const Eigen::Vector2d right = Eigen::Vector2d(d.y(), -d.x()).normalized();
    raw.push_back(route[i] + S * right);
  }
  return Clip(area, raw);
}

std::vector<Eigen::Vector3d> ContourSearch(const Polygon& area,
                                           const physics::Terrain& terrain,
                                           const physics::TerrainPeak& peak,
                                           double h,
                                           double S,
                                           double r0,
                                           double r1,
                                           double step) {
  std::vector<Eigen::Vector3d> out;
  // r grows by S per turn: r(theta) = r0 + S theta / (2 pi); the height follows the ground.
  const double turns = (r1 - r0) / S;
  const double total = 2.0 * M_PI * turns;
  for (double th = 0.0; th <= total + 1e-9; th += step) {
    const double r = r0 + S * th / (2.0 * M_PI);
    // Ellipse-shaped peaks: scale the radius by each axis' width relative to the larger one.
    const double wmax = std::max(peak.width_x_m, peak.width_y_m);
    const Eigen::Vector2d q =
        peak.center_W + Eigen::Vector2d(r * peak.width_x_m / wmax * std::cos(th),
                                        r * peak.width_y_m / wmax * std::sin(th));
    if (!Contains(area, q)) continue;
    out.emplace_back(q.x(), q.y(), terrain.Height(q) + h);
  }
  return out;
}

std::vector<Path> MultiUnitParallelSweep(const Polygon& area,
                                         int units,
                                         double S,
                                         const Eigen::Vector2d& start) {
  const auto [lo, hi] = Bounds(area);
  const bool long_x = (hi.x() - lo.x()) >= (hi.y() - lo.y());
  std::vector<Path> out;
  for (int k = 0; k < units; ++k) {
    // Strips across the long axis, each clipped to the area.
    Eigen::Vector2d a = lo, b = hi;
    if (long_x) {
      a.x() = lo.x() + (hi.x() - lo.x()) * k / units;
      b.x() = lo.x() + (hi.x() - lo.x()) * (k + 1) / units;
    } else {
      a.y() = lo.y() + (hi.y() - lo.y()) * k / units;
      b.y() = lo.y() + (hi.y() - lo.y()) * (k + 1) / units;
    }
    Path p = ParallelTrack(Rectangle(a, b), S, start);
    out.push_back(Clip(area, p));
  }
  return out;
}

}  // namespace swarm::planning
