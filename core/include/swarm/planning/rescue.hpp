// Rescue planning (thesis 6.5.2): survivors grouped into collections of bounded radius, rescue
// agents assigned to them, the transit flight level checked against the terrain.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "swarm/physics/terrain.hpp"

namespace swarm::planning {

struct Collection {
  Eigen::Vector2d center_W = Eigen::Vector2d::Zero();  ///< of the smallest enclosing circle
  double radius_m = 0.0;
  std::vector<int> members;  ///< indices into the survivor list
};

/// Greedy disk cover: candidate centres are the survivors and the midpoints of pairs closer
/// than 2 r; repeatedly take the candidate whose radius-r disk holds the most survivors not yet
/// collected. Greedy set cover uses at most H(n) = 1 + 1/2 + ... + 1/n times the fewest
/// collections possible with those candidate centres. Each collection's centre is then moved to
/// its members' smallest enclosing circle, whose radius is at most r.
std::vector<Collection> ClusterSurvivors(const std::vector<Eigen::Vector2d>& survivors_W,
                                         double radius_m);

/// Smallest circle enclosing the points (Welzl's algorithm, deterministic order).
Collection SmallestEnclosingCircle(const std::vector<Eigen::Vector2d>& points);

/// Rescuer for each collection: collections with more survivors choose first, each takes the
/// nearest rescuer not yet busy; with more collections than rescuers the rest start over.
std::vector<int> AssignRescuers(const std::vector<Collection>& collections,
                                const std::vector<Eigen::Vector2d>& rescuers_W);

/// True if a straight transit from `from_W` to `to_W` at altitude `level_m` (world z) stays
/// `margin_m` above the terrain everywhere (sampled every 5 m).
bool FlightLevelClears(const physics::Terrain& terrain,
                       const Eigen::Vector2d& from_W,
                       const Eigen::Vector2d& to_W,
                       double level_m,
                       double margin_m);

}  // namespace swarm::planning
