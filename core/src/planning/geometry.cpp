// Polygon area, containment and clipping.
#include "swarm/planning/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::planning {

double Area(const Polygon& p) {
  double twice = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(twice);
}

bool Contains(const Polygon& poly, const Eigen::Vector2d& q) {
  const size_t n = poly.size();
  if (n < 3) return false;
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    const Eigen::Vector2d ab = b - a, aq = q - a;
    const double cross = ab.x() * aq.y() - ab.y() * aq.x();
    if (std::abs(cross) <= 1e-9 * std::max(1.0, ab.norm()) && aq.dot(q - b) <= 1e-12) return true;
    if ((a.y() > q.y()) != (b.y() > q.y())) {
      const double x = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (q.x() < x) inside = !inside;
    }
  }
  return inside;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> Bounds(const Polygon& p) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const auto& v : p) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

Polygon Rectangle(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
}

double DatumRadius(double ground_area_m2) { return 0.5 * std::sqrt(ground_area_m2); }

Polygon DatumArea(const Eigen::Vector2d& lkp, double ground_area_m2, int sides) {
  const double r = DatumRadius(ground_area_m2);
  Polygon p;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * M_PI * k / sides;
    p.push_back(lkp + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

std::vector<Segment> ClipSegment(const Polygon& p,
                                 const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b) {
  // Parameters where ab crosses the boundary, then keep the pieces whose midpoint is inside.
  std::vector<double> ts = {0.0, 1.0};
  const Eigen::Vector2d d = b - a;
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d& c = p[i];
    const Eigen::Vector2d e = p[(i + 1) % p.size()] - c;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-15) continue;  // parallel
    const Eigen::Vector2d ac = c - a;
    const double t = (ac.x() * e.y() - ac.y() * e.x()) / den;
    const double s = (ac.x() * d.y() - ac.y() * d.x()) / den;
    if (t > 0.0 && t < 1.0 && s >= -1e-12 && s <= 1.0 + 1e-12) ts.push_back(t);
  }
  std::sort(ts.begin(), ts.end());
  std::vector<Segment> out;
  for (size_t i = 0; i + 1 < ts.size(); ++i) {
    if (ts[i + 1] - ts[i] < 1e-12) continue;
    const Eigen::Vector2d mid = a + 0.5 * (ts[i] + ts[i + 1]) * d;
    if (!Contains(p, mid)) continue;
    const Eigen::Vector2d from = a + ts[i] * d, to = a + ts[i + 1] * d;
    if (!out.empty() && (out.back().second - from).norm() < 1e-9) {
      out.back().second = to;  // contiguous: merge
    } else {
      out.emplace_back(from, to);
    }
  }
  return out;
}

std::vector<std::vector<Eigen::Vector2d>> ClipPolyline(const Polygon& p,
                                                       const std::vector<Eigen::Vector2d>& line) {
  std::vector<std::vector<Eigen::Vector2d>> pieces;
  bool open = false;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    for (const Segment& s : ClipSegment(p, line[i], line[i + 1])) {
      if (open && (pieces.back().back() - s.first).norm() < 1e-9) {
        pieces.back().push_back(s.second);
      } else {
        pieces.push_back({s.first, s.second});
      }
      open = (s.second - line[i + 1]).norm() < 1e-9;
    }
    if (ClipSegment(p, line[i], line[i + 1]).empty()) open = false;
  }
  return pieces;
}

Polygon ClipToHalfPlane(const Polygon& p,
                        const Eigen::Vector2d& on_line,
                        const Eigen::Vector2d& inward) {
  Polygon out;
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = p[i];
    const Eigen::Vector2d& b = p[(i + 1) % n];
    const double da = (a - on_line).dot(inward), db = (b - on_line).dot(inward);
    if (da >= 0.0) out.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

std::vector<Polygon> VoronoiCells(const Polygon& area, const std::vector<Eigen::Vector2d>& sites) {
  std::vector<Polygon> out;
  for (size_t k = 0; k < sites.size(); ++k) {
    Polygon cell = area;
    for (size_t j = 0; j < sites.size() && cell.size() >= 3; ++j) {
      if (j == k || (sites[j] - sites[k]).norm() < 1e-12) continue;
      cell = ClipToHalfPlane(cell, 0.5 * (sites[k] + sites[j]), sites[k] - sites[j]);
    }
    out.push_back(cell.size() >= 3 ? cell : Polygon{});
  }
  return out;
}

}  // namespace swarm::planning
