// Allocation of the uncovered area.
#include "swarm/coordination/allocation.hpp"

#include <algorithm>

#include "swarm/planning/geometry.hpp"
#include "swarm/planning/partition.hpp"

namespace swarm::coordination {
namespace {

// Position of a cell in the column-by-column boustrophedon order of the whole grid (the order
// RepartitionCells uses for its runs).
long OrderKey(const planning::CoverageGrid& g, int cell) {
  const int c = cell % g.cols(), r = cell / g.cols();
  return static_cast<long>(c) * g.rows() + (c % 2 == 0 ? r : g.rows() - 1 - r);
}

// Cells from `a` to `b` (inclusive, in sweep order) as up to three rectangles in W.
std::vector<types::Region> Span(const planning::CoverageGrid& g, int a, int b) {
  const int ca = a % g.cols(), cb = b % g.cols();
  const double s = g.cell_m();
  const Eigen::Vector2d o = g.origin_W();
  auto rect = [&](int c0, int c1, int r0, int r1) {  // inclusive cell ranges
    types::Region reg;
    reg.vertices_W = planning::Rectangle(o + s * Eigen::Vector2d(c0, r0),
                                         o + s * Eigen::Vector2d(c1 + 1, r1 + 1));
    return reg;
  };
  // Rows of column c from the row of cell x to the column's end (in its sweep direction).
  auto tail = [&](int c, int row) {
    return c % 2 == 0 ? std::make_pair(row, g.rows() - 1) : std::make_pair(0, row);
  };
  auto head = [&](int c, int row) {
    return c % 2 == 0 ? std::make_pair(0, row) : std::make_pair(row, g.rows() - 1);
  };
  const int ra = a / g.cols(), rb = b / g.cols();
  std::vector<types::Region> out;
  if (ca == cb) {
    out.push_back(rect(ca, ca, std::min(ra, rb), std::max(ra, rb)));
    return out;
  }
  const auto [t0, t1] = tail(ca, ra);
  out.push_back(rect(ca, ca, t0, t1));
  if (cb > ca + 1) out.push_back(rect(ca + 1, cb - 1, 0, g.rows() - 1));
  const auto [h0, h1] = head(cb, rb);
  out.push_back(rect(cb, cb, h0, h1));
  return out;
}

}  // namespace

types::Allocation ComputeAllocation(const planning::CoverageGrid& grid,
                                    std::vector<SearcherStatus> searchers,
                                    types::AgentId issuer,
                                    std::uint32_t term,
                                    std::uint32_t version,
                                    types::SearchPattern pattern,
                                    double mission_time_s) {
  types::Allocation out;
  out.issuer_id = issuer;
  out.term = term;
  out.version = version;
  out.mission_time_s = mission_time_s;
  std::sort(searchers.begin(), searchers.end(),
            [](const SearcherStatus& a, const SearcherStatus& b) { return a.id < b.id; });
  std::vector<Eigen::Vector2d> where;
  std::vector<double> weights;
  std::vector<types::AgentId> ids;
  for (const auto& s : searchers) {
    if (!s.available || s.health <= 0.0) continue;
    ids.push_back(s.id);
    where.push_back(s.p_W);
    weights.push_back(s.health);
  }
  if (ids.empty()) return out;
  const auto shares = planning::RepartitionCells(grid, grid.UncoveredCells(), where, weights);
  for (size_t k = 0; k < ids.size(); ++k) {
    if (shares[k].empty()) continue;
    types::AreaAssignment a;
    a.agent_id = ids[k];
    a.pattern = pattern;
    const auto [first, last] =
        std::minmax_element(shares[k].begin(), shares[k].end(),
                            [&](int x, int y) { return OrderKey(grid, x) < OrderKey(grid, y); });
    a.regions = Span(grid, *first, *last);
    out.assignments.push_back(std::move(a));
  }
  return out;
}

std::vector<types::AgentId> OwnersOf(const types::Allocation& allocation,
                                     const Eigen::Vector2d& p) {
  std::vector<types::AgentId> out;
  for (const auto& a : allocation.assignments) {
    for (const auto& r : a.regions) {
      // Cells are inside a region by their centre; regions are cell-aligned rectangles.
      if (planning::Contains(r.vertices_W, p)) {
        out.push_back(a.agent_id);
        break;
      }
    }
  }
  return out;
}

bool PartitionsUncovered(const types::Allocation& allocation, const planning::CoverageGrid& grid) {
  for (int cell : grid.UncoveredCells()) {
    if (OwnersOf(allocation, grid.CellCenter(cell)).size() != 1) return false;
  }
  return true;
}

bool Newer(const types::Allocation& a, const types::Allocation& b) {
  return a.term != b.term ? a.term > b.term : a.version > b.version;
}

}  // namespace swarm::coordination
