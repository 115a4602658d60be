// The console's map: the area, terrain shading, what is swept, tracks, agents with their
// headings, sightings, reports and rescue collections, rasterised to a grid of terminal cells.
// Pure: the curses front end only paints it, and tests read it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "console_model.hpp"

namespace swarm::gs {

enum class MapStyle : std::uint8_t {
  kOutside,     ///< beyond the search area
  kUncovered,   ///< in the area, not swept yet
  kCovered,     ///< in the area, swept
  kBoundary,    ///< the area's edge
  kTrack,       ///< where an agent has been
  kBase,        ///< the base
  kCollection,  ///< a rescue collection (its centre and rim)
  kSighting,    ///< a possible survivor, not yet reported
  kReport,      ///< a reported survivor, not yet rescued
  kRescued,     ///< a reported survivor whose collection was served
  kAgent,       ///< an agent (arrow: its heading)
  kLeader,      ///< the leader
  kAgentDown,   ///< an agent lost, failed or landed for good
  kLabel,       ///< an agent's id beside it
};

struct MapCell {
  char glyph = ' ';
  MapStyle style = MapStyle::kOutside;
};

struct MapImage {
  int width = 0;
  int height = 0;
  std::vector<MapCell> cells;                      ///< row-major, row 0 at the top (north)
  Eigen::Vector2d lo_W = Eigen::Vector2d::Zero();  ///< the world window shown
  Eigen::Vector2d hi_W = Eigen::Vector2d::Zero();
  double m_per_col = 1.0;  ///< a cell is twice as tall as wide: m_per_row = 2 m_per_col
  const MapCell& at(int col, int row) const {
    return cells[static_cast<size_t>(row * width + col)];
  }
  /// The terminal cell of a world point; false when outside the image.
  bool CellOf(const Eigen::Vector2d& p_W, int* col, int* row) const;
  /// One row as text (glyphs only).
  std::string Row(int row) const;
};

/// The arrow of a heading (ENU, rad from x): one of > / ^ \ < / v \ for the eight sectors.
char HeadingGlyph(double heading_rad);

/// Rasterises the model at console time now_s into width x height cells (at least 8 x 4).
MapImage RenderMap(const ConsoleModel& model, int width, int height, double now_s);

}  // namespace swarm::gs
