// Allocation of the uncovered area: always an exact partition, whatever the coverage so far,
// the roster and its order.
#include "swarm/coordination/allocation.hpp"

#include <algorithm>
#include <random>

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
      grid.RecordLook(Rectangle(c, c + Eigen::Vector2d(100 * u(rng), 100 * u(rng))), 0.9);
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
