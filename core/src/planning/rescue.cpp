// Survivor collections, rescuer assignment, flight level.
#include "swarm/planning/rescue.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::planning {
namespace {

struct Circle {
  Eigen::Vector2d c;
  double r;
  bool Holds(const Eigen::Vector2d& p) const { return (p - c).norm() <= r + 1e-9; }
};

Circle FromTwo(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return {0.5 * (a + b), 0.5 * (a - b).norm()};
}

Circle FromThree(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double d =
      2.0 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
  if (std::abs(d) < 1e-12) {  // collinear: the widest pair
    Circle best = FromTwo(a, b);
    for (const Circle& k : {FromTwo(a, c), FromTwo(b, c)}) {
      if (k.r > best.r) best = k;
    }
    return best;
  }
  const double a2 = a.squaredNorm(), b2 = b.squaredNorm(), c2 = c.squaredNorm();
  const Eigen::Vector2d o((a2 * (b.y() - c.y()) + b2 * (c.y() - a.y()) + c2 * (a.y() - b.y())) / d,
                          (a2 * (c.x() - b.x()) + b2 * (a.x() - c.x()) + c2 * (b.x() - a.x())) / d);
  return {o, (a - o).norm()};
}

}  // namespace

Collection SmallestEnclosingCircle(const std::vector<Eigen::Vector2d>& pts) {
  Collection out;
  if (pts.empty()) return out;
  // Iterative Welzl (move-to-front free version): expected linear for random order; the point
  // sets here are small, so the given order is fine and keeps it deterministic.
  Circle c{pts[0], 0.0};
  for (size_t i = 1; i < pts.size(); ++i) {
    if (c.Holds(pts[i])) continue;
    c = {pts[i], 0.0};
    for (size_t j = 0; j < i; ++j) {
      if (c.Holds(pts[j])) continue;
      c = FromTwo(pts[i], pts[j]);
      for (size_t k = 0; k < j; ++k) {
        if (!c.Holds(pts[k])) c = FromThree(pts[i], pts[j], pts[k]);
      }
    }
  }
  out.center_W = c.c;
  out.radius_m = c.r;
  return out;
}

std::vector<Collection> ClusterSurvivors(const std::vector<Eigen::Vector2d>& s, double r) {
  std::vector<Eigen::Vector2d> candidates = s;
  for (size_t i = 0; i < s.size(); ++i) {
    for (size_t j = i + 1; j < s.size(); ++j) {
      if ((s[i] - s[j]).norm() <= 2.0 * r) candidates.push_back(0.5 * (s[i] + s[j]));
    }
  }
  std::vector<bool> collected(s.size(), false);
  size_t left = s.size();
  std::vector<Collection> out;
  while (left > 0) {
    size_t best = 0, best_count = 0;
    for (size_t c = 0; c < candidates.size(); ++c) {
      size_t count = 0;
      for (size_t i = 0; i < s.size(); ++i) {
        if (!collected[i] && (s[i] - candidates[c]).norm() <= r + 1e-9) ++count;
      }
      if (count > best_count) {
        best_count = count;
        best = c;
      }
    }
    std::vector<Eigen::Vector2d> pts;
    Collection col;
    for (size_t i = 0; i < s.size(); ++i) {
      if (!collected[i] && (s[i] - candidates[best]).norm() <= r + 1e-9) {
        collected[i] = true;
        col.members.push_back(static_cast<int>(i));
        pts.push_back(s[i]);
      }
    }
    left -= col.members.size();
    const Collection mec = SmallestEnclosingCircle(pts);
    col.center_W = mec.center_W;
    col.radius_m = mec.radius_m;
    out.push_back(col);
  }
  return out;
}

std::vector<int> AssignRescuers(const std::vector<Collection>& cols,
                                const std::vector<Eigen::Vector2d>& rescuers) {
  std::vector<int> out(cols.size(), -1);
  if (rescuers.empty()) return out;
  std::vector<size_t> order(cols.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return cols[a].members.size() > cols[b].members.size();
  });
  std::vector<bool> busy(rescuers.size(), false);
  size_t busy_count = 0;
  for (size_t c : order) {
    if (busy_count == rescuers.size()) {  // everyone has one: a second round
      std::fill(busy.begin(), busy.end(), false);
      busy_count = 0;
    }
    int best = -1;
    for (size_t j = 0; j < rescuers.size(); ++j) {
      if (busy[j]) continue;
      if (best < 0 ||
          (rescuers[j] - cols[c].center_W).norm() < (rescuers[best] - cols[c].center_W).norm()) {
        best = static_cast<int>(j);
      }
    }
    busy[best] = true;
    ++busy_count;
    out[c] = best;
  }
  return out;
}

bool FlightLevelClears(const physics::Terrain& terrain,
                       const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b,
                       double level,
                       double margin) {
  const int n = std::max(1, static_cast<int>((b - a).norm() / 5.0));
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
    if (terrain.Height(p) + margin >= level) return false;
  }
  return true;
}

}  // namespace swarm::planning
