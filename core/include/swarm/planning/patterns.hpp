// IAMSAR search patterns as waypoint generators (thesis 5.3; IAMSAR manual vol. II). Symbols:
// W effective sweep width, S track spacing, C = W / S coverage factor. All patterns are clipped
// to the search area.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/physics/terrain.hpp"
#include "swarm/planning/geometry.hpp"

namespace swarm::planning {

using Path = std::vector<Eigen::Vector2d>;

/// Coverage factor C = W / S.
inline double CoverageFactor(double sweep_width_m, double spacing_m) {
  return sweep_width_m / spacing_m;
}

/// Parallel track (PS): legs parallel to the area's long axis, S apart, the first S/2 inside the
/// side and every leg ending S/2 inside the edge; starts at the corner nearest `start_W` (the
/// commence search point). Track length n (L - S) + (n - 1) S with n = ceil(width / S).
Path ParallelTrack(const Polygon& area, double spacing_m, const Eigen::Vector2d& start_W);
/// Creeping line (CS): the same with legs along the short axis, advancing along the long one.
Path CreepingLine(const Polygon& area, double spacing_m, const Eigen::Vector2d& start_W);
/// Sweep with legs along `heading_rad` (the primitive both of the above use).
Path BoustrophedonSweep(const Polygon& area,
                        double spacing_m,
                        double heading_rad,
                        const Eigen::Vector2d& start_W);

/// Expanding square (SS) from the datum: legs S, S, 2S, 2S, 3S, ..., all turns 90 degrees to the
/// same side (left), first leg along `heading_rad`, until a leg lies wholly outside the area
/// (then the area is covered) or `max_legs`; clipped to the area.
Path ExpandingSquare(const Polygon& area,
                     const Eigen::Vector2d& datum_W,
                     double spacing_m,
                     double heading_rad,
                     int max_legs = 400);

/// The expanding square as large as the area holds around the datum: its legs up to the first
/// that would not lie wholly inside the area (what it leaves is for a sweep of the cells left,
/// SweepCells). Empty when the datum is outside or not even the first leg fits.
Path ExpandingSquareWithin(const Polygon& area,
                           const Eigen::Vector2d& datum_W,
                           double spacing_m,
                           double heading_rad,
                           int max_legs = 400);

/// Sector search (VS): three equilateral triangles of side `radius_m` from the datum, 120-degree
/// turns all to the right, the first leg along `heading_rad`; `repeat` adds a second set
/// rotated 30 degrees so its legs fall between the first ones.
Path SectorSearch(const Polygon& area,
                  const Eigen::Vector2d& datum_W,
                  double radius_m,
                  double heading_rad,
                  bool repeat = false);

/// Track line (TS): along the intended route, then back along it offset by S to the right
/// (track-line return).
Path TrackLine(const Polygon& area, const Path& route_W, double spacing_m);

/// Contour search (CS around a hill): a descending spiral around a Gaussian peak, one turn per
/// ring S apart outward from `start_radius_m`, keeping `sensor_height_m` above the terrain;
/// 3-D waypoints every `step_rad` of turn, clipped to the area.
std::vector<Eigen::Vector3d> ContourSearch(const Polygon& area,
                                           const physics::Terrain& terrain,
                                           const physics::TerrainPeak& peak,
                                           double sensor_height_m,
                                           double spacing_m,
                                           double start_radius_m,
                                           double end_radius_m,
                                           double step_rad = 0.1);

/// Multi-unit parallel sweep: the area cut into `units` strips across the long axis, one
/// parallel track each (IAMSAR multi-unit PS). Element k is unit k's path.
std::vector<Path> MultiUnitParallelSweep(const Polygon& area,
                                         int units,
                                         double spacing_m,
                                         const Eigen::Vector2d& start_W);

/// Length of a path.
double PathLength(const Path& p);

}  // namespace swarm::planning
