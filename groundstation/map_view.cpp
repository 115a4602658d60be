#include "map_view.hpp"

#include <algorithm>
#include <cmath>

#include "swarm/physics/terrain.hpp"
#include "swarm/planning/geometry.hpp"

namespace swarm::gs {

namespace {

// Terrain shading, low to high.
constexpr char kShade[] = " .:-=+*#%";
constexpr int kShades = 9;

}  // namespace

bool MapImage::CellOf(const Eigen::Vector2d& p, int* col, int* row) const {
  if (!p.allFinite()) return false;
  const double c = (p.x() - lo_W.x()) / m_per_col;
  const double r = (hi_W.y() - p.y()) / (2.0 * m_per_col);
  if (c < 0.0 || r < 0.0 || c >= width || r >= height) return false;
  *col = static_cast<int>(c);
  *row = static_cast<int>(r);
  return true;
}

std::string MapImage::Row(int row) const {
  std::string s;
  for (int c = 0; c < width; ++c) s += at(c, row).glyph;
  return s;
}

char HeadingGlyph(double h) {
  if (!std::isfinite(h)) return 'o';
  const double tau = 2.0 * M_PI;
  const double a = std::fmod(std::fmod(h, tau) + tau, tau);  // [0, 2 pi)
  static const char kArrow[8] = {'>', '/', '^', '\\', '<', '/', 'v', '\\'};
  return kArrow[static_cast<int>(std::floor(a / (tau / 8.0) + 0.5)) % 8];
}

MapImage RenderMap(const ConsoleModel& model, int width, int height, double now_s) {
  const mission::Scenario& sc = model.scenario();
  MapImage img;
  img.width = std::max(8, width);
  img.height = std::max(4, height);
  img.cells.assign(static_cast<size_t>(img.width * img.height), MapCell{});
  // The window: the area, the base and every agent's start, with a margin; a cell is twice
  // as tall as wide (terminal fonts).
  auto [lo, hi] = sc.AreaBounds();
  lo = lo.cwiseMin(sc.base_W);
  hi = hi.cwiseMax(sc.base_W);
  for (const auto& a : sc.agents) {
    lo = lo.cwiseMin(a.start_W.head<2>());
    hi = hi.cwiseMax(a.start_W.head<2>());
  }
  const Eigen::Vector2d margin = 0.03 * (hi - lo) + Eigen::Vector2d::Constant(5.0);
  lo -= margin;
  hi += margin;
  img.m_per_col = std::max((hi.x() - lo.x()) / img.width, (hi.y() - lo.y()) / (2.0 * img.height));
  // Centre the window in the image.
  const Eigen::Vector2d size(img.m_per_col * img.width, 2.0 * img.m_per_col * img.height);
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  img.lo_W = mid - 0.5 * size;
  img.hi_W = mid + 0.5 * size;
  auto centre = [&](int c, int r) {
    return Eigen::Vector2d(img.lo_W.x() + (c + 0.5) * img.m_per_col,
                           img.hi_W.y() - (r + 0.5) * 2.0 * img.m_per_col);
  };
  auto put = [&](const Eigen::Vector2d& p, char g, MapStyle s) {
    int c = 0, r = 0;
    if (!img.CellOf(p, &c, &r)) return false;
    img.cells[static_cast<size_t>(r * img.width + c)] = {g, s};
    return true;
  };

  // Terrain shading and coverage.
  const physics::Terrain terrain(sc.terrain);
  const double top = std::max(1.0, terrain.MaxHeight());
  const auto& grid = model.tracker().grid();
  for (int r = 0; r < img.height; ++r) {
    for (int c = 0; c < img.width; ++c) {
      const Eigen::Vector2d p = centre(c, r);
      MapCell& cell = img.cells[static_cast<size_t>(r * img.width + c)];
      const int shade = std::clamp(static_cast<int>(terrain.Height(p) / top * (kShades - 1) + 0.5),
                                   0, kShades - 1);
      cell.glyph = kShade[shade];
      if (!planning::Contains(sc.area_W, p)) {
        cell.style = MapStyle::kOutside;
        continue;
      }
      const int k = grid.CellAt(p);
      cell.style = k >= 0 && grid.Swept(k) ? MapStyle::kCovered : MapStyle::kUncovered;
      if (cell.glyph == ' ') cell.glyph = cell.style == MapStyle::kCovered ? ' ' : '.';
    }
  }
  // The boundary: every edge walked at a fraction of a cell.
  for (size_t k = 0; k < sc.area_W.size(); ++k) {
    const Eigen::Vector2d a = sc.area_W[k], b = sc.area_W[(k + 1) % sc.area_W.size()];
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(len / (0.5 * img.m_per_col)));
    const bool horizontal = std::abs(b.x() - a.x()) >= std::abs(b.y() - a.y());
    for (int i = 0; i <= n; ++i) {
      put(a + (b - a) * (static_cast<double>(i) / n), horizontal ? '-' : '|', MapStyle::kBoundary);
    }
  }
  for (const auto& v : sc.area_W) put(v, '+', MapStyle::kBoundary);
  // Tracks.
  // Tracks: the segments between the points, walked at half a cell.
  auto trace = [&](const Eigen::Vector2d& p) {
    int c = 0, r = 0;
    if (!img.CellOf(p, &c, &r)) return;
    MapCell& cell = img.cells[static_cast<size_t>(r * img.width + c)];
    if (cell.style != MapStyle::kBoundary) cell = {'.', MapStyle::kTrack};
  };
  for (const auto& [id, track] : model.tracks()) {
    for (size_t k = 0; k < track.size(); ++k) {
      trace(track[k]);
      if (k == 0) continue;
      const Eigen::Vector2d a = track[k - 1], b = track[k];
      const int n = std::min(2000, static_cast<int>((b - a).norm() / (0.5 * img.m_per_col)));
      for (int i = 1; i < n; ++i) trace(a + (b - a) * (static_cast<double>(i) / n));
    }
  }
  put(sc.base_W, 'B', MapStyle::kBase);
  // Rescue collections: the rim (when it spans cells) and the centre.
  for (const auto& [id, task] : model.tracker().tasks()) {
    if (task.radius_m > img.m_per_col) {
      const int n = std::max(8, static_cast<int>(2.0 * M_PI * task.radius_m / img.m_per_col));
      for (int i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * i / n;
        put(task.center_W + task.radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)), 'o',
            MapStyle::kCollection);
      }
    }
    put(task.center_W, 'O', MapStyle::kCollection);
  }
  for (const auto& p : model.sightings()) put(p, '?', MapStyle::kSighting);
  for (const auto& [id, d] : model.tracker().detections()) {
    bool served = false;
    for (const auto& [tid, task] : model.tracker().tasks()) {
      if (task.status != types::RescueStatus::kDelivered) continue;
      served = served || std::count(task.detection_ids.begin(), task.detection_ids.end(), id);
    }
    put(d.p_W.head<2>(), served ? '+' : 'X', served ? MapStyle::kRescued : MapStyle::kReport);
  }
  // Agents last, with their ids to the right where there is room.
  for (const auto& row : model.Rows(now_s)) {
    if (!row.heard) continue;
    const bool down = row.status == coordination::MemberStatus::kLost ||
                      row.status == coordination::MemberStatus::kFailed ||
                      row.state.mode == types::Mode::kFailed;
    const MapStyle style = down         ? MapStyle::kAgentDown
                           : row.leader ? MapStyle::kLeader
                                        : MapStyle::kAgent;
    const Eigen::Vector2d p = row.state.p_W.head<2>();
    const bool moving = row.speed_m_s > 0.5 || row.state.p_W.z() > 1.0;
    if (!put(p, down ? 'x' : (moving ? HeadingGlyph(row.heading_rad) : 'o'), style)) continue;
    int c = 0, r = 0;
    img.CellOf(p, &c, &r);
    const std::string label = std::to_string(row.id);
    for (size_t k = 0; k < label.size() && c + 1 + static_cast<int>(k) < img.width; ++k) {
      MapCell& cell = img.cells[static_cast<size_t>(r * img.width + c + 1 + static_cast<int>(k))];
      if (cell.style == MapStyle::kAgent || cell.style == MapStyle::kLeader) break;
      cell = {label[k], MapStyle::kLabel};
    }
  }
  return img;
}

}  // namespace swarm::gs
