// Area partition among agents.
#include "swarm/planning/partition.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "swarm/planning/patterns.hpp"

namespace swarm::planning {
namespace {

// The rectangle's cut axis (the long one) and the strip [a, b] along it.
Polygon StripRect(
    const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, bool cut_x, double a, double b) {
  return cut_x ? Rectangle({a, lo.y()}, {b, hi.y()}) : Rectangle({lo.x(), a}, {hi.x(), b});
}

void Fill(Strip* s, const Eigen::Vector2d& start, double S, double v) {
  const Path p = ParallelTrack(s->area_W, S, start);
  s->transit_m = p.empty() ? 0.0 : (p.front() - start).norm();
  s->sweep_m = PathLength(p);
  s->time_s = (s->transit_m + s->sweep_m) / v;
}

// Agents ordered along the cut axis, so strip k goes to the k-th of them.
std::vector<size_t> OrderAlong(const std::vector<Eigen::Vector2d>& starts, bool cut_x) {
  std::vector<size_t> order(starts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) {
    return cut_x ? starts[i].x() < starts[j].x() : starts[i].y() < starts[j].y();
  });
  return order;
}

}  // namespace

std::vector<Strip> EqualStrips(
    const Polygon& area, int n, double S, const std::vector<Eigen::Vector2d>& starts, double v) {
  const auto [lo, hi] = Bounds(area);
  const bool cut_x = (hi.x() - lo.x()) >= (hi.y() - lo.y());
  const double a0 = cut_x ? lo.x() : lo.y(), a1 = cut_x ? hi.x() : hi.y();
  const auto order = OrderAlong(starts, cut_x);
  std::vector<Strip> out(n);
  for (int k = 0; k < n; ++k) {
    out[k].area_W = StripRect(lo, hi, cut_x, a0 + (a1 - a0) * k / n, a0 + (a1 - a0) * (k + 1) / n);
    Fill(&out[k], starts[order[k]], S, v);
  }
  // Back to the agents' own order.
  std::vector<Strip> mine(n);
  for (int k = 0; k < n; ++k) mine[order[k]] = out[k];
  return mine;
}

namespace {

double Makespan(const std::vector<Strip>& strips) {
  double t = 0.0;
  for (const auto& s : strips) t = std::max(t, s.time_s);
  return t;
}

// The transit-aware strips cut along x (else along y).
std::vector<Strip> StripsCutAlong(const Polygon& area,
                                  const std::vector<Eigen::Vector2d>& starts,
                                  double S,
                                  double v,
                                  bool cut_x) {
  const int n = static_cast<int>(starts.size());
  const auto bounds = Bounds(area);  // not a structured binding: the lambda below captures it
  const Eigen::Vector2d lo = bounds.first, hi = bounds.second;
  const double a0 = cut_x ? lo.x() : lo.y(), a1 = cut_x ? hi.x() : hi.y();
  // Legs of the spacing S, the last one partial; with more agents than that, one leg each, as
  // wide as the area over the agents (narrower than S: more overlap, no agent left idle).
  const int legs_of_S = static_cast<int>(std::ceil((a1 - a0) / S - 1e-9));
  const int legs = std::max(n, legs_of_S);
  const double leg_w = legs > legs_of_S ? (a1 - a0) / legs : S;
  const auto order = OrderAlong(starts, cut_x);
  // Time of the k-th agent sweeping `count` legs from leg `first` on.
  auto time_of = [&](int k, int first, int count) {
    Strip s;
    const double a = a0 + first * leg_w;
    const double b = first + count >= legs ? a1 : a + count * leg_w;
    s.area_W = StripRect(lo, hi, cut_x, a, b);
    Fill(&s, starts[order[k]], S, v);
    return s;
  };
  // Legs are whole: the continuous widths w_k = (T v - x_k) / (L / S + 1) become a binary
  // search on the common finish time T, each agent in turn taking as many legs as fit in T.
  auto counts_for = [&](double T, std::vector<int>* counts) {
    counts->assign(n, 0);
    int first = 0;
    for (int k = 0; k < n && first < legs; ++k) {
      int c = 0;
      while (first + c < legs && time_of(k, first, c + 1).time_s <= T) ++c;
      (*counts)[k] = c;
      first += c;
    }
    return first >= legs;
  };
  double lo_t = 0.0, hi_t = time_of(0, 0, legs).time_s * 2.0 + 1.0;
  std::vector<int> counts;
  for (int iter = 0; iter < 60; ++iter) {
    const double mid = 0.5 * (lo_t + hi_t);
    (counts_for(mid, &counts) ? hi_t : lo_t) = mid;
  }
  counts_for(hi_t, &counts);
  std::vector<Strip> out(n);
  int first = 0;
  for (int k = 0; k < n; ++k) {
    // An agent with no legs still gets a (degenerate) strip at its neighbour's edge.
    out[order[k]] = time_of(k, first, counts[k]);
    first += counts[k];
  }
  return out;
}

}  // namespace

// Cut across the long axis, or along it where that finishes sooner: four searchers at one end
// of a 3000 x 300 m strip took blocks of it one after another, the last one 2.2 km away, where
// a long strip each finishes in one pass.
std::vector<Strip> TransitAwareStrips(const Polygon& area,
                                      const std::vector<Eigen::Vector2d>& starts,
                                      double S,
                                      double v) {
  const auto [lo, hi] = Bounds(area);
  const bool long_x = (hi.x() - lo.x()) >= (hi.y() - lo.y());
  auto across = StripsCutAlong(area, starts, S, v, long_x);
  auto along = StripsCutAlong(area, starts, S, v, !long_x);
  return Makespan(along) < Makespan(across) - 1e-6 ? along : across;
}

double SearchTimeLowerBound(double A, int n, double W, double v, double far) {
  return std::max(A / (n * W * v), far / v);
}

std::vector<std::vector<int>> RepartitionCells(const CoverageGrid& grid,
                                               const std::vector<int>& cells,
                                               const std::vector<Eigen::Vector2d>& agents,
                                               const std::vector<double>& weights) {
  const size_t k = agents.size();
  std::vector<std::vector<int>> out(k);
  if (k == 0 || cells.empty()) return out;
  // Sweep order: by column, alternating direction, so each run is a compact band.
  std::vector<int> order = cells;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const int ca = a % grid.cols(), cb = b % grid.cols();
    if (ca != cb) return ca < cb;
    const int ra = a / grid.cols(), rb = b / grid.cols();
    return (ca % 2 == 0) ? ra < rb : ra > rb;
  });
  double total = 0.0;
  for (double wgt : weights) total += std::max(0.0, wgt);
  std::vector<std::vector<int>> runs;
  size_t at = 0;
  double acc = 0.0;
  for (size_t j = 0; j < k; ++j) {
    acc += total > 0.0 ? std::max(0.0, weights[j]) / total : 1.0 / static_cast<double>(k);
    const size_t end =
        j + 1 == k
            ? order.size()
            : std::min(order.size(),
                       static_cast<size_t>(std::llround(acc * static_cast<double>(order.size()))));
    runs.emplace_back(order.begin() + at, order.begin() + end);
    at = end;
  }
  // Each run to the nearest agent still free (largest runs choose first).
  std::vector<size_t> by_size(k);
  std::iota(by_size.begin(), by_size.end(), 0);
  std::stable_sort(by_size.begin(), by_size.end(),
                   [&](size_t a, size_t b) { return runs[a].size() > runs[b].size(); });
  std::vector<bool> taken(k, false);
  for (size_t r : by_size) {
    if (runs[r].empty()) continue;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int cell : runs[r]) c += grid.CellCenter(cell);
    c /= static_cast<double>(runs[r].size());
    size_t best = k;
    for (size_t j = 0; j < k; ++j) {
      if (!taken[j] && weights[j] > 0.0 &&
          (best == k || (agents[j] - c).norm() < (agents[best] - c).norm())) {
        best = j;
      }
    }
    if (best == k) {
      for (size_t j = 0; j < k; ++j) {
        if (!taken[j]) best = j;
      }
    }
    taken[best] = true;
    out[best] = runs[r];
  }
  return out;
}

}  // namespace swarm::planning
