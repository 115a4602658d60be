// Allocation of the uncovered area: always an exact partition, whatever the coverage so far,
// the roster and its order.
#include "swarm/coordination/allocation.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>
#include <tuple>

#include <gtest/gtest.h>

#include "swarm/planning/geometry.hpp"

namespace swarm::coordination {
namespace {

using planning::CoverageGrid;
using planning::Rectangle;

TEST(AllocationTest, PartitionsTheUncoveredAreaOverRandomCases) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double w = 200 + 800 * u(rng), h = 200 + 800 * u(rng);
    CoverageGrid grid(Rectangle({0, 0}, {w, h}), 10.0 + 20.0 * u(rng));
    const int looks = static_cast<int>(30 * u(rng));
    for (int k = 0; k < looks; ++k) {
      const Eigen::Vector2d c(w * u(rng), h * u(rng));
      grid.RecordLook(Rectangle(c, c + Eigen::Vector2d(100 * u(rng), 100 * u(rng))), 1.0);
    }
    std::vector<SearcherStatus> roster;
    const int n = 1 + static_cast<int>(9 * u(rng));
    for (int i = 1; i <= n; ++i) {
      roster.push_back({static_cast<types::AgentId>(i), u(rng) > 0.2, u(rng), {w * u(rng), 0}});
    }
    const types::Allocation a =
        ComputeAllocation(grid, roster, 1, 3, static_cast<std::uint32_t>(trial),
                          types::SearchPattern::kParallelTrack, 12.0);
    bool anyone = false;
    for (const auto& s : roster) anyone |= s.available && s.health > 0.0;
    if (!anyone) {
      EXPECT_TRUE(a.assignments.empty());
      continue;
    }
    ASSERT_TRUE(PartitionsUncovered(a, grid)) << "trial " << trial;
    for (const auto& as : a.assignments) {
      EXPECT_LE(as.regions.size(), 3u);
      const auto it = std::find_if(roster.begin(), roster.end(),
                                   [&](const SearcherStatus& s) { return s.id == as.agent_id; });
      ASSERT_NE(it, roster.end());
      EXPECT_TRUE(it->available);  // nobody unavailable gets work
    }
    // The same inputs in another order give the same allocation (any agent can recompute it).
    std::shuffle(roster.begin(), roster.end(), rng);
    EXPECT_EQ(ComputeAllocation(grid, roster, 1, 3, static_cast<std::uint32_t>(trial),
                                types::SearchPattern::kParallelTrack, 12.0),
              a);
  }
}

TEST(AllocationTest, ReallocationAfterAFailureHandsOutOnlyWhatIsLeft) {
  // Given five searchers sharing 1 km^2
  CoverageGrid grid(Rectangle({0, 0}, {1000, 1000}), 10.0);
  std::vector<SearcherStatus> roster;
  for (int i = 1; i <= 5; ++i) {
    roster.push_back({static_cast<types::AgentId>(i), true, 1.0, {200.0 * i - 100, 0}});
  }
  const types::Allocation first =
      ComputeAllocation(grid, roster, 5, 1, 1, types::SearchPattern::kParallelTrack, 0.0);
  ASSERT_EQ(first.assignments.size(), 5u);
  ASSERT_TRUE(PartitionsUncovered(first, grid));
  // When half the area is swept and agent 2 fails
  grid.RecordLook(Rectangle({0, 0}, {1000, 500}), 1.0);
  roster[1].available = false;
  roster[2].health = 0.5;  // agent 3 is ailing: a smaller share
  const types::Allocation next =
      ComputeAllocation(grid, roster, 5, 1, 2, types::SearchPattern::kParallelTrack, 300.0);
  // Then the rest is split among the four others, nothing swept is handed out again
  EXPECT_TRUE(PartitionsUncovered(next, grid));
  EXPECT_EQ(next.assignments.size(), 4u);
  EXPECT_TRUE(OwnersOf(next, {500, 505}).size() == 1u);
  for (const auto& as : next.assignments) EXPECT_NE(as.agent_id, 2);
  EXPECT_TRUE(Newer(next, first));
  types::Allocation later_term = first;
  later_term.term = 2;
  EXPECT_TRUE(Newer(later_term, next));  // a new term wins whatever the version
}

}  // namespace
}  // namespace swarm::coordination

namespace swarm::coordination {
namespace {

TEST(CellsToRegionsTest, EachCellInExactlyOneRectangleAndNoOtherCell) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    planning::CoverageGrid grid(planning::Rectangle({0, 0}, {300, 200}), 10.0);
    std::vector<int> cells;
    for (int c = 0; c < grid.CellCount(); ++c) {
      if (u(rng) < 0.3) cells.push_back(c);
    }
    const auto regions = CellsToRegions(grid, cells);
    for (int c = 0; c < grid.CellCount(); ++c) {
      int inside = 0;
      for (const auto& r : regions) inside += planning::Contains(r.vertices_W, grid.CellCenter(c));
      const bool wanted = std::find(cells.begin(), cells.end(), c) != cells.end();
      ASSERT_EQ(inside, wanted ? 1 : 0) << "trial " << trial << " cell " << c;
    }
  }
  // A solid block is one rectangle.
  planning::CoverageGrid grid(planning::Rectangle({0, 0}, {100, 100}), 10.0);
  std::vector<int> block;
  for (int r = 2; r < 6; ++r) {
    for (int c = 3; c < 8; ++c) block.push_back(r * grid.cols() + c);
  }
  EXPECT_EQ(CellsToRegions(grid, block).size(), 1u);
}

TEST(ReallocateTest, OrphansGoToTheAvailableAndTheRestIsKept) {
  int fresh_count = 0;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const double w = 300 + 700 * u(rng), h = 300 + 700 * u(rng);
    planning::CoverageGrid grid(planning::Rectangle({0, 0}, {w, h}), 10.0 + 10.0 * u(rng));
    const int n = 2 + static_cast<int>(6 * u(rng));
    std::vector<SearcherStatus> all;
    for (int i = 1; i <= n; ++i) {
      all.push_back({static_cast<types::AgentId>(i), true, 0.5 + 0.5 * u(rng), {w * u(rng), 0}});
    }
    const types::Allocation first =
        ComputeAllocation(grid, all, 1, 1, 1, types::SearchPattern::kParallelTrack, 0.0);
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector2d c(w * u(rng), h * u(rng));
      grid.RecordLook(planning::Rectangle(c, c + Eigen::Vector2d(80, 80)), 1.0);
    }
    // Some searchers fail; the rest share their uncovered cells.
    std::vector<SearcherStatus> now = all;
    std::vector<types::AgentId> alive;
    for (auto& s : now) {
      s.available = u(rng) > 0.4;
      if (s.available) alive.push_back(s.id);
    }
    const double range = u(rng) < 0.5 ? 0.0 : 200.0;
    const types::Allocation next = Reallocate(first, grid, now, range, 2, 2, 2, 10.0);
    if (alive.empty()) {
      EXPECT_TRUE(next.assignments.empty());
      continue;
    }
    ASSERT_TRUE(PartitionsUncovered(next, grid)) << "trial " << trial;
    EXPECT_TRUE(OrphanCells(next, grid, alive).empty());
    for (const auto& a : next.assignments) {
      EXPECT_TRUE(std::find(alive.begin(), alive.end(), a.agent_id) != alive.end());
      EXPECT_LE(a.regions.size(), kMaxRegionsPerAssignment);
    }
    // Unless it had to start afresh, everyone available keeps its own uncovered cells.
    const auto before = OwnerMap(first, grid), after = OwnerMap(next, grid);
    bool kept = true;
    for (int c : grid.UncoveredCells()) {
      const auto owner = before[static_cast<size_t>(c)];
      if (std::find(alive.begin(), alive.end(), owner) != alive.end()) {
        kept = kept && after[static_cast<size_t>(c)] == owner;
      }
    }
    const bool fresh =
        next == ComputeAllocation(grid, now, 2, 2, 2, types::SearchPattern::kParallelTrack, 10.0);
    EXPECT_TRUE(kept || fresh) << "trial " << trial;
    fresh_count += fresh ? 1 : 0;
  }
  // Starting afresh is the exception, even with ragged coverage like this.
  EXPECT_LT(fresh_count, 30);
}

// 400 x 100 m in 10 m cells, in four 100 m columns of searchers 1-4, each at the middle of its
// column; 3 and 4 have swept theirs, 2 most of its own: 1 holds 100 uncovered cells, 2 thirty.
struct FourColumns {
  planning::CoverageGrid grid{planning::Rectangle({0, 0}, {400, 100}), 10.0};
  std::vector<SearcherStatus> all;
  types::Allocation first;
  FourColumns() {
    for (int i = 1; i <= 4; ++i) {
      all.push_back({static_cast<types::AgentId>(i), true, 1.0, {100.0 * i - 50.0, 50.0}});
    }
    first = ComputeAllocation(grid, all, 1, 1, 1, types::SearchPattern::kParallelTrack, 0.0);
    grid.RecordLook(planning::Rectangle({200, 0}, {400, 100}), 1.0);  // columns 3 and 4
    grid.RecordLook(planning::Rectangle({100, 0}, {170, 100}), 1.0);  // most of column 2
  }
  // The uncovered cells `id` holds under an owner map.
  int Held(const std::vector<types::AgentId>& owner, types::AgentId id) const {
    int n = 0;
    for (int c : grid.UncoveredCells()) n += owner[static_cast<size_t>(c)] == id;
    return n;
  }
};

TEST(RebalanceTest, TheBusiestSearchersCellsAreSharedWithTheIdleOnesNearThem) {
  const FourColumns f;
  const auto& [grid, all, first] = std::tie(f.grid, f.all, f.first);
  const auto before = OwnerMap(first, grid);
  const auto held = [&](const std::vector<types::AgentId>& owner, types::AgentId id) {
    return f.Held(owner, id);
  };
  ASSERT_EQ(held(before, 1), 100);
  ASSERT_EQ(held(before, 2), 30);
  const auto next =
      Rebalance(first, OwnerMap(first, grid), grid, all, {25, std::nullopt}, 1, 1, 2, 30.0);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->version, 2u);
  ASSERT_TRUE(PartitionsUncovered(*next, grid));
  const auto after = OwnerMap(*next, grid);
  // 1's hundred cells cut in three, 1 and the two idle ones, each of at least 25; 2 keeps its
  // own thirty.
  EXPECT_EQ(held(after, 2), 30);
  EXPECT_GE(held(after, 1), 25);
  EXPECT_GE(held(after, 3), 25);
  EXPECT_GE(held(after, 4), 25);
  EXPECT_EQ(held(after, 1) + held(after, 3) + held(after, 4) + held(after, 2), 130);
  for (int c : grid.UncoveredCells()) {
    if (before[static_cast<size_t>(c)] == 2) {
      EXPECT_EQ(after[static_cast<size_t>(c)], 2);
    }
  }
  for (const auto& a : next->assignments) EXPECT_LE(a.regions.size(), kMaxRegionsPerAssignment);
  // Shares of at least 40: only one helper, the nearer of 3 and 4.
  const auto one =
      Rebalance(first, OwnerMap(first, grid), grid, all, {40, std::nullopt}, 1, 1, 2, 30.0);
  ASSERT_TRUE(one.has_value());
  const auto owner = OwnerMap(*one, grid);
  EXPECT_GE(held(owner, 3), 40);
  EXPECT_EQ(held(owner, 4), 0);
  // Nothing when no share would hold 51, or no one is idle, or the idle one cannot take area.
  EXPECT_FALSE(Rebalance(first, OwnerMap(first, grid), grid, all, {51, std::nullopt}, 1, 1, 2, 30.0)
                   .has_value());
  std::vector<SearcherStatus> busy = {all[0], all[1]};
  EXPECT_FALSE(
      Rebalance(first, OwnerMap(first, grid), grid, busy, {25, std::nullopt}, 1, 1, 2, 30.0)
          .has_value());
  std::vector<SearcherStatus> spent = all;
  spent[2].available = false;
  spent[3].health = 0.0;
  EXPECT_FALSE(
      Rebalance(first, OwnerMap(first, grid), grid, spent, {25, std::nullopt}, 1, 1, 2, 30.0)
          .has_value());
}

TEST(RebalanceTest, AHelperIsTakenOnlyFromWithinHalfTheFlightItWouldSpare) {
  // Given the four columns: 3 and 4 are idle 155 m and 255 m from 1's nearest cell
  const FourColumns f;
  const auto& [grid, all, first] = std::tie(f.grid, f.all, f.first);
  const auto held = [&](const types::Allocation& a, types::AgentId id) {
    return f.Held(OwnerMap(a, grid), id);
  };
  // Tracks 50 m apart sweep 1's hectare in two tracks of 50 m: 185 m of flight from where 1
  // is, 92.7 m the half; 2's thirty cells are too few to share. Nobody is near enough.
  planning::CellSweepParams sweep;
  sweep.cell_m = 10.0;
  sweep.spacing_m = 50.0;
  sweep.sweep_width_m = 50.0 / 0.95;
  sweep.merge_gap_m = 50.0;
  EXPECT_FALSE(
      Rebalance(first, OwnerMap(first, grid), grid, all, {25, sweep}, 1, 1, 2, 30.0).has_value());
  // With its one turn costing 200 m the flight is 385 m: 3 is within the half, 4 is not
  sweep.turn_cost_m = 200.0;
  const auto next = Rebalance(first, OwnerMap(first, grid), grid, all, {25, sweep}, 1, 1, 2, 30.0);
  ASSERT_TRUE(next.has_value());
  EXPECT_GE(held(*next, 3), 25);
  EXPECT_EQ(held(*next, 4), 0);
  EXPECT_EQ(held(*next, 1) + held(*next, 3), 100);
  // And parameters that make no sense are refused
  EXPECT_THROW(Rebalance(first, OwnerMap(first, grid), grid, all, {0, std::nullopt}, 1, 1, 2, 30.0),
               std::invalid_argument);
  sweep.spacing_m = 5.0;  // under a cell
  EXPECT_THROW(Rebalance(first, OwnerMap(first, grid), grid, all, {25, sweep}, 1, 1, 2, 30.0),
               std::invalid_argument);
}

TEST(ReallocateTest, OnlySearchersInRangeTakeOver) {
  planning::CoverageGrid grid(planning::Rectangle({0, 0}, {400, 100}), 10.0);
  types::Allocation a;
  types::AreaAssignment left, right;
  left.agent_id = 1;
  left.regions.push_back({planning::Rectangle({0, 0}, {200, 100})});
  right.agent_id = 2;
  right.regions.push_back({planning::Rectangle({200, 0}, {400, 100})});
  a.assignments = {left, right};
  // Agent 2 failed; agent 1 is near its area, agent 3 far away.
  const std::vector<SearcherStatus> roster = {
      {1, true, 1.0, {190, 50}}, {2, false, 1.0, {300, 50}}, {3, true, 1.0, {5000, 50}}};
  const auto next = Reallocate(a, grid, roster, 500.0, 1, 2, 1, 0.0);
  ASSERT_TRUE(PartitionsUncovered(next, grid));
  for (const auto& as : next.assignments) EXPECT_NE(as.agent_id, 3) << "out of range";
  // Nobody in range: every available searcher takes part.
  const auto far = Reallocate(a, grid, roster, 1.0, 1, 2, 1, 0.0);
  ASSERT_TRUE(PartitionsUncovered(far, grid));
  EXPECT_EQ(far.assignments.size(), 2u);
}

}  // namespace
}  // namespace swarm::coordination
