// Task allocation and re-allocation (thesis alg. 6.1): the uncovered part of the search area
// cut among the healthy searchers, by health, as a versioned allocation stamped with the term.
// Deterministic in its inputs, so any agent holding the same merged coverage and roster
// computes the same allocation: a leader dying mid-allocation loses nothing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/planning/cell_sweep.hpp"
#include "swarm/planning/coverage.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::coordination {

struct SearcherStatus {
  types::AgentId id = types::kNoAgent;
  bool available = true;  ///< alive, searching, not returning or failed
  double health = 1.0;    ///< weight of its share, 0..1
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
};

/// Allocates the uncovered cells of `grid` among the available searchers (ordered by id, so the
/// result does not depend on the order given). Each share is a contiguous run of cells in the
/// grid's column-by-column sweep order, sized by health; in W it is at most three rectangles
/// (a partial column, whole columns, a partial column), so shares never overlap.
types::Allocation ComputeAllocation(const planning::CoverageGrid& grid,
                                    std::vector<SearcherStatus> searchers,
                                    types::AgentId issuer,
                                    std::uint32_t term,
                                    std::uint32_t version,
                                    types::SearchPattern pattern,
                                    double mission_time_s);

/// Agents whose assignment contains the cell's centre.
std::vector<types::AgentId> OwnersOf(const types::Allocation& allocation,
                                     const Eigen::Vector2d& p_W);

/// True if every uncovered area cell of `grid` lies in exactly one assignment (the invariant
/// the fault harness checks).
bool PartitionsUncovered(const types::Allocation& allocation, const planning::CoverageGrid& grid);

/// The newer of two allocations: higher term, then higher version.
bool Newer(const types::Allocation& a, const types::Allocation& b);

/// The owner of every grid cell (by its centre), kNoAgent where nobody holds it.
std::vector<types::AgentId> OwnerMap(const types::Allocation& allocation,
                                     const planning::CoverageGrid& grid);

/// Grid cells as few cell-aligned rectangles: maximal runs of rows per column, merged across
/// neighbouring columns with the same run. Each cell centre lies in exactly one rectangle.
std::vector<types::Region> CellsToRegions(const planning::CoverageGrid& grid,
                                          std::vector<int> cells);

/// Uncovered area cells whose owner is not among `available` (nobody holds them, or their
/// holder failed, was lost or went home).
std::vector<int> OrphanCells(const types::Allocation& allocation,
                             const planning::CoverageGrid& grid,
                             const std::vector<types::AgentId>& available);

/// Algorithm 6.1: the orphaned cells are shared among the available searchers in range (within
/// `range_m` of an orphaned cell; every available one when `range_m` <= 0 or none is in range)
/// by health; every available searcher keeps what it holds, the others' assignments are
/// dropped. If a share would need more regions than the topic carries, the whole uncovered
/// area is allocated afresh (ComputeAllocation). Either way PartitionsUncovered holds.
/// The same from an owner map already computed (OwnerMap), so a caller that keeps one does not
/// rebuild it.
std::vector<int> OrphanCells(const std::vector<types::AgentId>& owner,
                             const planning::CoverageGrid& grid,
                             const std::vector<types::AgentId>& available);

types::Allocation Reallocate(const types::Allocation& current,
                             const planning::CoverageGrid& grid,
                             std::vector<SearcherStatus> searchers,
                             double range_m,
                             types::AgentId issuer,
                             std::uint32_t term,
                             std::uint32_t version,
                             double mission_time_s);

/// Regions one assignment may hold (the IDL bound).
constexpr std::size_t kMaxRegionsPerAssignment = 16;

/// How work is shared with idle searchers (Rebalance).
struct RebalanceParams {
  int min_share_cells = 1;  ///< every share holds this many cells or more
  /// How the busy one would sweep its cells (SweepCells from where it is): a helper is taken
  /// only if its way to the nearest of them is shorter than half that flight (flying there
  /// takes less than the half it would spare). None: helpers from any distance.
  std::optional<planning::CellSweepParams> sweep;
  bool IsValid(std::string* error) const;
};

/// Work shared with idle searchers: the uncovered cells of the able searcher holding the most
/// (at least twice `min_share_cells`) are cut (RepartitionCells, by position and health)
/// between it and the able searchers holding no uncovered cell within reach of those cells
/// (RebalanceParams), nearest first, as many as leave every share `min_share_cells` or more;
/// when none is within reach of the busiest, the next busiest is tried. The helpers' old
/// assignments (all swept) are replaced by their shares, the busy one's by its own; everyone
/// else keeps theirs. Nothing when no searcher is idle, none holds that much with a helper in
/// reach, or the shares would not fit the topic.
/// Hybrid searchers each held a Voronoi cell of their meeting points; one whose cell took in a
/// long corner of the area swept it alone for 300 s while the others hovered done, and all went
/// home on low packs with 99.97 % swept (fuzz seed 3965). A helper from the far side of the
/// case study flew 80 s to a share its owner would have swept in less.
/// `owner` is OwnerMap of `current`, as the leader keeps it.
/// @throws std::invalid_argument if `params` is not valid.
std::optional<types::Allocation> Rebalance(const types::Allocation& current,
                                           const std::vector<types::AgentId>& owner,
                                           const planning::CoverageGrid& grid,
                                           std::vector<SearcherStatus> searchers,
                                           const RebalanceParams& params,
                                           types::AgentId issuer,
                                           std::uint32_t term,
                                           std::uint32_t version,
                                           double mission_time_s);

}  // namespace swarm::coordination
