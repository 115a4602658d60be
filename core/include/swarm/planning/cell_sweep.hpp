// A sweep of scattered cells: what an earlier pass, a pattern or another searcher left
// unseen, covered by tracks only where such cells lie. The cells are cut into bands one track
// spacing wide at most, across the axis that gives the shorter flight (turns counted); each band's
// cells are joined into runs along it; each run is one track down the band's middle, and the tracks
// are flown nearest first. A band holds whole rows of cells: as many as fit in the spacing and half
// a cell more (rounded to cells, the spacing loses a cell's worth at most), never more than the
// sweep width, so every cell of a band lies under a footprint on its track. Pure.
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
/// where the last one ended. Bands of one stretch of cells (rows less than a spacing apart)
/// share its width evenly, as a parallel track does; each track ends half a spacing inside its
/// run (the footprint sees the rest), and a run shorter than a spacing is a track of 2 m
/// through its middle. No cells: no tracks.
/// @throws std::invalid_argument if `params` is not valid.
Path SweepCells(const std::vector<Eigen::Vector2d>& centres_W,
                const CellSweepParams& params,
                const Eigen::Vector2d& start_W);

/// The flight a sweep of `tracks` (as SweepCells gives them) takes from `start_W`, in metres:
/// the way to the first track, the tracks and the straight ways between them, and each turn
/// from one track to the next at `turn_cost_m`.
double SweepFlightM(const Path& tracks, const Eigen::Vector2d& start_W, double turn_cost_m);

}  // namespace swarm::planning
