// Planar geometry for search planning: polygons (counter-clockwise, world frame W, metres) and
// clipping of lines and segments to them.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

namespace swarm::planning {

using Polygon = std::vector<Eigen::Vector2d>;
using Segment = std::pair<Eigen::Vector2d, Eigen::Vector2d>;

double Area(const Polygon& p);
/// Inside or on the boundary.
bool Contains(const Polygon& p, const Eigen::Vector2d& q);
/// Axis-aligned bounds (min, max).
std::pair<Eigen::Vector2d, Eigen::Vector2d> Bounds(const Polygon& p);
Polygon Rectangle(const Eigen::Vector2d& min_W, const Eigen::Vector2d& max_W);

/// Search datum (thesis eq. 5.1): radius R_a = sqrt(A_g) / 2 around the last known position for
/// a ground sensing area A_g.
double DatumRadius(double ground_area_m2);
/// The datum circle as a polygon of `sides` vertices (counter-clockwise) around `lkp_W`.
Polygon DatumArea(const Eigen::Vector2d& lkp_W, double ground_area_m2, int sides = 64);

/// The parts of segment ab inside the polygon, in order from a to b.
std::vector<Segment> ClipSegment(const Polygon& p,
                                 const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b);
/// Clips a polyline: the pieces inside, each a polyline, in flight order.
std::vector<std::vector<Eigen::Vector2d>> ClipPolyline(const Polygon& p,
                                                       const std::vector<Eigen::Vector2d>& line);

/// The part of polygon p on the side of the line through `on_line` that `inward` points to
/// (Sutherland-Hodgman against one half-plane).
Polygon ClipToHalfPlane(const Polygon& p,
                        const Eigen::Vector2d& on_line,
                        const Eigen::Vector2d& inward);

/// Voronoi cells of `sites` within the area: cell k holds the points nearer site k than any
/// other (each cell is the area clipped by the bisectors, so it is convex if the area is).
std::vector<Polygon> VoronoiCells(const Polygon& area, const std::vector<Eigen::Vector2d>& sites);

}  // namespace swarm::planning
