// A sweep of scattered cells: what an earlier pass, a pattern or another searcher left unseen,
// covered by tracks only where such cells lie. Across the axis that gives the shorter flight
// (turns counted) the cells are cut into bands of whole rows, each as many rows as fit in the
// track spacing and half a cell more, never more than the sweep width (so every cell of a band
// lies under a footprint on its middle); each band's cells are joined into runs along it, each
// run is one track down the band's middle, and the tracks are flown nearest first. Pure.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/planning/patterns.hpp"

namespace swarm::planning {

struct CellSweepParams {
  double cell_m = 10.0;        ///< the cells' side
  double spacing_m = 0.0;      ///< the track spacing S
  double sweep_width_m = 0.0;  ///< the footprint's width W (at least S)
  double merge_gap_m = 0.0;    ///< runs of one band closer than this are one track
  /// What each turn from one track to the next costs, as metres of straight flight, when the
  /// axes are weighed (a turn of radius R at speed with overruns d: about pi R + 2 d).
  double turn_cost_m = 0.0;
  bool IsValid(std::string* error) const;
};

/// Tracks over the cells whose centres are given, as pairs of points (track k from
/// out[2k] to out[2k + 1]) in flight order from `start_W`: each starts at the end nearest to
/// where the last one ended. The bands of one stretch of cells (rows less than a spacing
/// apart) share its rows as evenly as whole rows allow, as a parallel track shares its width;
/// each track ends half a spacing inside its run (the footprint sees the rest), and a run
/// shorter than a spacing is a track of 2 m through its middle. No cells: no tracks.
/// @throws std::invalid_argument if `params` is not valid.
Path SweepCells(const std::vector<Eigen::Vector2d>& centres_W,
                const CellSweepParams& params,
                const Eigen::Vector2d& start_W);

/// The flight a sweep of `tracks` (as SweepCells gives them) takes from `start_W`, in metres:
/// the way to the first track, the tracks and the straight ways between them, and each turn
/// from one track to the next at `turn_cost_m`.
double SweepFlightM(const Path& tracks, const Eigen::Vector2d& start_W, double turn_cost_m);

}  // namespace swarm::planning
