// Allocation of the uncovered area.
#include "swarm/coordination/allocation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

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

std::vector<types::AgentId> OwnerMap(const types::Allocation& allocation,
                                     const planning::CoverageGrid& g) {
  std::vector<types::AgentId> owner(static_cast<size_t>(g.CellCount()), types::kNoAgent);
  for (const auto& a : allocation.assignments) {
    for (const auto& r : a.regions) {
      if (r.vertices_W.size() < 3) continue;
      const auto span = g.Spanned(r.vertices_W);
      for (int row = span.r0; row <= span.r1; ++row) {
        for (int col = span.c0; col <= span.c1; ++col) {
          const int cell = row * g.cols() + col;
          auto& slot = owner[static_cast<size_t>(cell)];
          if (slot == types::kNoAgent && planning::Contains(r.vertices_W, g.CellCenter(cell))) {
            slot = a.agent_id;
          }
        }
      }
    }
  }
  return owner;
}

std::vector<types::Region> CellsToRegions(const planning::CoverageGrid& g, std::vector<int> cells) {
  std::sort(cells.begin(), cells.end(), [&](int a, int b) {
    const int ca = a % g.cols(), cb = b % g.cols();
    return ca != cb ? ca < cb : a < b;
  });
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  const double s = g.cell_m();
  const Eigen::Vector2d o = g.origin_W();
  std::vector<types::Region> out;
  auto close = [&](int c0, int c1, int r0, int r1) {
    types::Region reg;
    reg.vertices_W = planning::Rectangle(o + s * Eigen::Vector2d(c0, r0),
                                         o + s * Eigen::Vector2d(c1 + 1, r1 + 1));
    out.push_back(std::move(reg));
  };
  // Open rectangles by row run (r0, r1) -> (first column, last column).
  std::map<std::pair<int, int>, std::pair<int, int>> open;
  size_t i = 0;
  while (i < cells.size()) {
    const int col = cells[i] % g.cols();
    std::vector<std::pair<int, int>> runs;
    while (i < cells.size() && cells[i] % g.cols() == col) {
      const int r0 = cells[i] / g.cols();
      int r1 = r0;
      ++i;
      while (i < cells.size() && cells[i] % g.cols() == col && cells[i] / g.cols() == r1 + 1) {
        ++r1;
        ++i;
      }
      runs.emplace_back(r0, r1);
    }
    // Rectangles that do not continue into this column are finished.
    for (auto it = open.begin(); it != open.end();) {
      const bool continues = it->second.second == col - 1 &&
                             std::find(runs.begin(), runs.end(), it->first) != runs.end();
      if (continues) {
        ++it;
      } else {
        close(it->second.first, it->second.second, it->first.first, it->first.second);
        it = open.erase(it);
      }
    }
    for (const auto& run : runs) {
      auto it = open.find(run);
      if (it != open.end()) {
        it->second.second = col;
      } else {
        open[run] = {col, col};
      }
    }
  }
  for (const auto& [run, span] : open) close(span.first, span.second, run.first, run.second);
  return out;
}

std::vector<int> OrphanCells(const std::vector<types::AgentId>& owner,
                             const planning::CoverageGrid& grid,
                             const std::vector<types::AgentId>& available) {
  const std::set<types::AgentId> ok(available.begin(), available.end());
  std::vector<int> out;
  for (int cell : grid.UncoveredCells()) {
    if (!ok.count(owner[static_cast<size_t>(cell)])) out.push_back(cell);
  }
  return out;
}

std::vector<int> OrphanCells(const types::Allocation& allocation,
                             const planning::CoverageGrid& grid,
                             const std::vector<types::AgentId>& available) {
  return OrphanCells(OwnerMap(allocation, grid), grid, available);
}

namespace {

// The searchers that can take area, ordered by id (so no result depends on the order given).
std::vector<SearcherStatus> Able(std::vector<SearcherStatus> searchers) {
  std::sort(searchers.begin(), searchers.end(),
            [](const SearcherStatus& a, const SearcherStatus& b) { return a.id < b.id; });
  std::vector<SearcherStatus> able;
  for (const auto& s : searchers) {
    if (s.available && s.health > 0.0) able.push_back(s);
  }
  return able;
}

// A share's cells plus the covered cells between them in each column: who holds a covered cell
// does not matter, and filling the gaps keeps a share of a ragged remainder to few rectangles.
std::vector<int> FillCoveredGaps(const planning::CoverageGrid& g, const std::vector<int>& cells) {
  std::map<int, std::vector<int>> rows_by_col;
  for (int c : cells) rows_by_col[c % g.cols()].push_back(c / g.cols());
  std::vector<int> out;
  for (auto& [col, rows] : rows_by_col) {
    std::sort(rows.begin(), rows.end());
    for (size_t i = 0; i < rows.size(); ++i) {
      out.push_back(rows[i] * g.cols() + col);
      if (i + 1 == rows.size()) break;
      bool covered = true;
      for (int r = rows[i] + 1; r < rows[i + 1] && covered; ++r)
        covered = g.Swept(r * g.cols() + col);
      if (!covered) continue;
      for (int r = rows[i] + 1; r < rows[i + 1]; ++r) out.push_back(r * g.cols() + col);
    }
  }
  return out;
}

}  // namespace

types::Allocation Reallocate(const types::Allocation& current,
                             const planning::CoverageGrid& grid,
                             std::vector<SearcherStatus> searchers,
                             double range_m,
                             types::AgentId issuer,
                             std::uint32_t term,
                             std::uint32_t version,
                             double mission_time_s) {
  const std::vector<SearcherStatus> able = Able(std::move(searchers));
  types::Allocation out;
  out.issuer_id = issuer;
  out.term = term;
  out.version = version;
  out.mission_time_s = mission_time_s;
  if (able.empty()) return out;
  std::vector<types::AgentId> ids;
  for (const auto& s : able) ids.push_back(s.id);
  const std::vector<int> orphans = OrphanCells(current, grid, ids);

  // Who takes part: the able searchers within range of an orphaned cell.
  std::vector<size_t> takers;
  for (size_t k = 0; k < able.size(); ++k) {
    double nearest = orphans.empty() ? 0.0 : std::numeric_limits<double>::infinity();
    for (int cell : orphans) {
      nearest = std::min(nearest, (grid.CellCenter(cell) - able[k].p_W).norm());
    }
    if (range_m <= 0.0 || nearest <= range_m) takers.push_back(k);
  }
  if (takers.empty()) {
    for (size_t k = 0; k < able.size(); ++k) takers.push_back(k);
  }
  std::vector<Eigen::Vector2d> where;
  std::vector<double> weights;
  for (size_t k : takers) {
    where.push_back(able[k].p_W);
    weights.push_back(able[k].health);
  }
  std::vector<std::vector<int>> shares(able.size());
  if (!orphans.empty()) {
    const auto cut = planning::RepartitionCells(grid, orphans, where, weights);
    for (size_t j = 0; j < takers.size(); ++j) shares[takers[j]] = cut[j];
  }
  types::SearchPattern pattern = types::SearchPattern::kParallelTrack;
  for (size_t k = 0; k < able.size(); ++k) {
    types::AreaAssignment a;
    a.agent_id = able[k].id;
    a.pattern = pattern;
    for (const auto& held : current.assignments) {
      if (held.agent_id != a.agent_id) continue;
      a.regions = held.regions;
      if (held.pattern != types::SearchPattern::kNone) a.pattern = held.pattern;
    }
    for (auto& r : CellsToRegions(grid, FillCoveredGaps(grid, shares[k]))) {
      a.regions.push_back(std::move(r));
    }
    if (a.regions.size() > kMaxRegionsPerAssignment) {
      return ComputeAllocation(grid, searchers, issuer, term, version, pattern, mission_time_s);
    }
    if (!a.regions.empty()) out.assignments.push_back(std::move(a));
  }
  return out;
}

namespace {

// The uncovered cells each able searcher holds.
std::map<types::AgentId, std::vector<int>> HeldUncovered(const std::vector<types::AgentId>& owner,
                                                         const planning::CoverageGrid& grid,
                                                         const std::vector<SearcherStatus>& able) {
  std::map<types::AgentId, std::vector<int>> held;
  for (const auto& s : able) held[s.id];
  for (int c : grid.UncoveredCells()) {
    const auto it = held.find(owner[static_cast<size_t>(c)]);
    if (it != held.end()) it->second.push_back(c);
  }
  return held;
}

// The idle searchers within reach of `busy`'s cells (RebalanceParams), nearest first.
std::vector<const SearcherStatus*> HelpersFor(const SearcherStatus& busy,
                                              const std::vector<int>& cells,
                                              std::vector<const SearcherStatus*> idle,
                                              const planning::CoverageGrid& grid,
                                              const RebalanceParams& params) {
  std::vector<Eigen::Vector2d> centres;
  for (int c : cells) centres.push_back(grid.CellCenter(c));
  double reach = std::numeric_limits<double>::infinity();
  if (params.sweep) {
    const planning::Path sweep = planning::SweepCells(centres, *params.sweep, busy.p_W);
    reach = 0.5 * planning::SweepFlightM(sweep, busy.p_W, params.sweep->turn_cost_m);
  }
  std::vector<std::pair<double, const SearcherStatus*>> near;
  for (const auto* s : idle) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& c : centres) d = std::min(d, (c - s->p_W).norm());
    if (d <= reach) near.emplace_back(d, s);
  }
  std::stable_sort(near.begin(), near.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<const SearcherStatus*> out;
  for (const auto& [d, s] : near) out.push_back(s);
  return out;
}

// Who shares whose cells: the busiest with an idle searcher in reach (the first by id of those
// tied) first, then those idle ones, as many as leave every share min_share cells; nobody
// when there is none.
std::vector<const SearcherStatus*> Takers(const std::vector<SearcherStatus>& able,
                                          const std::map<types::AgentId, std::vector<int>>& held,
                                          const planning::CoverageGrid& grid,
                                          const RebalanceParams& params) {
  const auto min_share = static_cast<size_t>(params.min_share_cells);  // validated: >= 1
  std::vector<const SearcherStatus*> idle, busy;
  for (const auto& s : able) {
    const size_t n = held.at(s.id).size();
    if (n == 0) idle.push_back(&s);
    if (n >= 2 * min_share) busy.push_back(&s);
  }
  if (idle.empty()) return {};  // and no sweep is weighed
  std::stable_sort(busy.begin(), busy.end(), [&](const auto* a, const auto* b) {
    return held.at(a->id).size() > held.at(b->id).size();
  });
  for (const auto* b : busy) {
    const std::vector<int>& cells = held.at(b->id);
    auto helpers = HelpersFor(*b, cells, idle, grid, params);
    if (helpers.empty()) continue;
    helpers.resize(std::min(helpers.size(), cells.size() / min_share - 1));
    std::vector<const SearcherStatus*> takers = {b};
    takers.insert(takers.end(), helpers.begin(), helpers.end());
    return takers;
  }
  return {};
}

}  // namespace

bool RebalanceParams::IsValid(std::string* error) const {
  if (min_share_cells < 1) {
    if (error)
      *error = "min_share_cells must be at least 1, got " + std::to_string(min_share_cells);
    return false;
  }
  if (std::string why; sweep && !sweep->IsValid(&why)) {
    if (error) *error = "sweep: " + why;
    return false;
  }
  return true;
}

std::optional<types::Allocation> Rebalance(const types::Allocation& current,
                                           const std::vector<types::AgentId>& owner_now,
                                           const planning::CoverageGrid& grid,
                                           std::vector<SearcherStatus> searchers,
                                           const RebalanceParams& params,
                                           types::AgentId issuer,
                                           std::uint32_t term,
                                           std::uint32_t version,
                                           double mission_time_s) {
  if (std::string error; !params.IsValid(&error)) {
    throw std::invalid_argument("RebalanceParams: " + error);
  }
  const std::vector<SearcherStatus> able = Able(std::move(searchers));
  const auto held = HeldUncovered(owner_now, grid, able);
  const auto takers = Takers(able, held, grid, params);
  if (takers.empty()) return std::nullopt;
  std::vector<Eigen::Vector2d> where;
  std::vector<double> weights;
  for (const auto* s : takers) {
    where.push_back(s->p_W);
    weights.push_back(s->health);
  }
  const auto cut = planning::RepartitionCells(grid, held.at(takers[0]->id), where, weights);
  types::Allocation out = current;
  out.issuer_id = issuer;
  out.term = term;
  out.version = version;
  out.mission_time_s = mission_time_s;
  for (size_t k = 0; k < takers.size(); ++k) {
    auto regions = CellsToRegions(grid, FillCoveredGaps(grid, cut[k]));
    if (regions.size() > kMaxRegionsPerAssignment) return std::nullopt;
    auto it = std::find_if(out.assignments.begin(), out.assignments.end(),
                           [&](const auto& a) { return a.agent_id == takers[k]->id; });
    if (it == out.assignments.end()) {
      types::AreaAssignment a;
      a.agent_id = takers[k]->id;
      a.pattern = types::SearchPattern::kParallelTrack;
      it = out.assignments.insert(out.assignments.end(), a);
    }
    it->regions = std::move(regions);
  }
  // Each share held by its taker, whatever else the others' regions overlap.
  const auto owner = OwnerMap(out, grid);
  for (size_t k = 0; k < takers.size(); ++k) {
    for (int c : cut[k]) {
      if (owner[static_cast<size_t>(c)] != takers[k]->id) return std::nullopt;
    }
  }
  return out;
}

}  // namespace swarm::coordination
