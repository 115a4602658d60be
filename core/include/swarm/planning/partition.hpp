// Cutting a search area among agents: equal strips (thesis 6.3.2), transit-aware strips that
// let agents starting from one base finish together, and re-partition of what is left.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "swarm/planning/coverage.hpp"
#include "swarm/planning/geometry.hpp"

namespace swarm::planning {

struct Strip {
  Polygon area_W;          ///< a rectangle
  double transit_m = 0.0;  ///< from the agent's start to the strip's commence point
  double sweep_m = 0.0;    ///< parallel-track length inside the strip
  double time_s = 0.0;     ///< (transit + sweep) / speed
};

/// N equal strips across the long axis of a rectangular area.
std::vector<Strip> EqualStrips(const Polygon& area,
                               int n,
                               double spacing_m,
                               const std::vector<Eigen::Vector2d>& starts_W,
                               double speed_m_s);

/// Strips whose widths let agents starting from one base finish together. In the continuous
/// idealisation, with transit x_k and legs of length L, w_k = (T v - x_k) / (L / S + 1); here
/// the legs are whole, so a binary search finds the smallest common finish time T for which
/// the agents, in order along the cut axis, each taking as many legs as fit in T, cover the
/// area. Agents that get no leg get an empty strip. Cut across the long axis, or along it where
/// that gives the earlier finish.
std::vector<Strip> TransitAwareStrips(const Polygon& area,
                                      const std::vector<Eigen::Vector2d>& starts_W,
                                      double spacing_m,
                                      double speed_m_s);

/// Lower bound on the search time: max(A / (N W v), D_far / v).
double SearchTimeLowerBound(
    double area_m2, int agents, double sweep_width_m, double speed_m_s, double farthest_m);

/// Re-partition of the uncovered cells among agents: cells in sweep (boustrophedon) order, cut
/// into contiguous runs with sizes proportional to each agent's weight (its health), each run
/// to the agent nearest its centroid. Every cell goes to exactly one agent. Element k lists
/// the cells of agent k.
std::vector<std::vector<int>> RepartitionCells(const CoverageGrid& grid,
                                               const std::vector<int>& cells,
                                               const std::vector<Eigen::Vector2d>& agents_W,
                                               const std::vector<double>& weights);

}  // namespace swarm::planning
