// Tracks over scattered cells: see cell_sweep.hpp.
#include "swarm/planning/cell_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarm::planning {
namespace {

constexpr double kShortTrackHalfM = 1.0;

// A track along axis `along` at cross coordinate `w`, from u0 to u1.
struct Track {
  double u0 = 0.0, u1 = 0.0, w = 0.0;
};

// Cells as (along, across) coordinates for the axis.
using Cells = std::vector<std::pair<double, double>>;

// The bands of the cells across the axis: stretches of rows less than a spacing apart, each
// cut into as few bands of whole rows as the widest band allows, as even as whole rows allow.
// Each band as [lo, hi).
std::vector<std::pair<double, double>> Bands(std::vector<double> rows, const CellSweepParams& p) {
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  std::vector<std::pair<double, double>> bands;
  const double widest = std::min(p.spacing_m + 0.5 * p.cell_m, p.sweep_width_m);
  const int per_band = std::max(1, static_cast<int>(std::floor(widest / p.cell_m + 1e-9)));
  size_t i = 0;
  while (i < rows.size()) {
    size_t j = i;
    while (j + 1 < rows.size() && rows[j + 1] - rows[j] < p.spacing_m) ++j;
    const int m = static_cast<int>(std::lround((rows[j] - rows[i]) / p.cell_m)) + 1;
    const int n = (m + per_band - 1) / per_band;
    double lo = rows[i] - 0.5 * p.cell_m;
    for (int k = 0; k < n; ++k) {
      const int count = m / n + (k < m % n ? 1 : 0);
      bands.emplace_back(lo, lo + count * p.cell_m);
      lo += count * p.cell_m;
    }
    i = j + 1;
  }
  return bands;
}

// The runs of one band's cells along the axis (cells' along coordinates, sorted), merged where
// closer than the merge gap, each as one track.
void RunsOf(std::vector<double> along,
            double w,
            const CellSweepParams& p,
            std::vector<Track>* out) {
  std::sort(along.begin(), along.end());
  const double half = 0.5 * p.cell_m;
  size_t i = 0;
  while (i < along.size()) {
    size_t j = i;
    while (j + 1 < along.size() && along[j + 1] - along[j] - p.cell_m <= p.merge_gap_m) ++j;
    const double lo = along[i] - half, hi = along[j] + half;
    // Half a spacing inside each end; a run too short for that is a short track at its middle.
    const double inset = std::min(0.5 * p.spacing_m, 0.5 * (hi - lo) - kShortTrackHalfM);
    out->push_back({lo + inset, hi - inset, w});
    i = j + 1;
  }
}

std::vector<Track> TracksAlong(const Cells& cells, const CellSweepParams& p) {
  std::vector<double> rows;
  for (const auto& c : cells) rows.push_back(c.second);
  std::vector<Track> tracks;
  for (const auto& [lo, hi] : Bands(rows, p)) {
    std::vector<double> along;
    for (const auto& c : cells) {
      if (c.second >= lo && c.second < hi) along.push_back(c.first);
    }
    RunsOf(std::move(along), 0.5 * (lo + hi), p, &tracks);
  }
  return tracks;
}

Eigen::Vector2d Point(int axis, double u, double w) {
  return axis == 0 ? Eigen::Vector2d(u, w) : Eigen::Vector2d(w, u);
}

// The tracks nearest first from `start`, each entered at its nearer end.
Path NearestFirst(std::vector<Track> tracks, int axis, Eigen::Vector2d at) {
  Path out;
  while (!tracks.empty()) {
    size_t best = 0;
    bool reversed = false;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < tracks.size(); ++k) {
      const double d0 = (Point(axis, tracks[k].u0, tracks[k].w) - at).norm();
      const double d1 = (Point(axis, tracks[k].u1, tracks[k].w) - at).norm();
      if (std::min(d0, d1) < best_d) {
        best_d = std::min(d0, d1);
        best = k;
        reversed = d1 < d0;
      }
    }
    const Track& t = tracks[best];
    const Eigen::Vector2d a = Point(axis, reversed ? t.u1 : t.u0, t.w);
    const Eigen::Vector2d b = Point(axis, reversed ? t.u0 : t.u1, t.w);
    out.push_back(a);
    out.push_back(b);
    at = b;
    tracks.erase(tracks.begin() + static_cast<long>(best));
  }
  return out;
}

}  // namespace

bool CellSweepParams::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) return fail("cell_m must be positive");
  if (!(spacing_m >= cell_m) || !std::isfinite(spacing_m)) {
    return fail("spacing_m must be at least cell_m");
  }
  if (!(sweep_width_m >= spacing_m) || !std::isfinite(sweep_width_m)) {
    return fail("sweep_width_m must be at least spacing_m");
  }
  if (!(merge_gap_m >= 0.0) || !std::isfinite(merge_gap_m)) {
    return fail("merge_gap_m must be non-negative");
  }
  if (!(turn_cost_m >= 0.0) || !std::isfinite(turn_cost_m)) {
    return fail("turn_cost_m must be non-negative");
  }
  return true;
}

double SweepFlightM(const Path& tracks, const Eigen::Vector2d& start, double turn_cost_m) {
  if (tracks.empty()) return 0.0;
  double len = (tracks.front() - start).norm();
  for (size_t k = 1; k < tracks.size(); ++k) len += (tracks[k] - tracks[k - 1]).norm();
  return len + turn_cost_m * static_cast<double>(tracks.size() / 2 - 1);
}

Path SweepCells(const std::vector<Eigen::Vector2d>& centres,
                const CellSweepParams& params,
                const Eigen::Vector2d& start) {
  if (std::string error; !params.IsValid(&error)) {
    throw std::invalid_argument("CellSweepParams: " + error);
  }
  Path best;
  double best_len = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    Cells cells;
    for (const auto& c : centres) cells.emplace_back(c[axis], c[1 - axis]);
    Path path = NearestFirst(TracksAlong(cells, params), axis, start);
    const double len = SweepFlightM(path, start, params.turn_cost_m);
    if (len < best_len - 1e-9) {
      best_len = len;
      best = std::move(path);
    }
  }
  return best;
}

}  // namespace swarm::planning
