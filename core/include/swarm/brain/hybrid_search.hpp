// Hybrid search (thesis 6.5.2): each searcher takes the Voronoi cell of its meeting point and
// flies an expanding square from the cell's datum (the peak of a mountain in it, flown at the
// search height above the slopes: a contour search; else the meeting point), as large as the
// cell holds: no leg leaves the cell. What the square leaves uncovered is swept as in
// distributed search (tracks only where cells are left, SweepCells). (The thesis' swarm meets at
// the meeting points at the end to exchange what it found; this one exchanges it by radio all
// along.)
#pragma once

#include <optional>

#include "swarm/brain/search_strategy.hpp"

namespace swarm::brain {

class HybridSearch : public SearchStrategy {
 public:
  /// The plan, or nullopt when it cannot be built (fewer meeting points than searchers, or
  /// no searcher).
  static std::optional<HybridSearch> Build(const StrategyInputs& in);

  types::Allocation Initial() const override { return initial_; }
  /// The expanding square of this agent's cell, within it: once.
  planning::Path OwnTrack(const types::Region& r) override;

  const Eigen::Vector2d& datum_W() const { return datum_W_; }

 private:
  HybridSearch() = default;
  types::Allocation initial_;
  bool own_cell_ = false;  // this agent has a cell (a searcher with a non-empty one)
  bool flown_ = false;
  types::Region region_;
  Eigen::Vector2d datum_W_ = Eigen::Vector2d::Zero();
  double spacing_m_ = 0.0;
};

}  // namespace swarm::brain
