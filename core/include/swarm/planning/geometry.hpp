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

/// The parts of segment ab inside the polygon, in order from a to b.
std::vector<Segment> ClipSegment(const Polygon& p,
                                 const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b);
/// Clips a polyline: the pieces inside, each a polyline, in flight order.
std::vector<std::vector<Eigen::Vector2d>> ClipPolyline(const Polygon& p,
                                                       const std::vector<Eigen::Vector2d>& line);

}  // namespace swarm::planning
