// Hybrid search: Voronoi cells of the meeting points, the square from the datum (a peak's top
// when the cell holds a mountain), flown once, every leg within the cell.
#include <gtest/gtest.h>

#include <set>

#include "strategy_fixture.hpp"
#include "swarm/brain/hybrid_search.hpp"

namespace swarm::brain {
namespace {

using testing::Area;
using testing::Built;
using testing::ExpectEveryCellOwnedOnce;

TEST(HybridSearch, EachSearcherSquaresItsCellFromItsDatumOnce) {
  Built b(Area("hybrid"), 4);
  auto h = HybridSearch::Build(b.in);
  ASSERT_TRUE(h.has_value());
  const auto a = h->Initial();
  EXPECT_EQ(a.assignments.size(), 4u);
  ExpectEveryCellOwnedOnce(a, b.grid);
  // Agent 4's meeting point (450, 300) is in a cell holding the 100 m peak: the square
  // expands from the peak (a contour search of the mountain).
  EXPECT_TRUE(h->datum_W().isApprox(Eigen::Vector2d(450, 300)));
  types::Region mine, other;
  for (const auto& as : a.assignments) (as.agent_id == 4 ? mine : other) = as.regions.front();
  EXPECT_TRUE(h->OwnTrack(other).empty()) << "another's cell is not this agent's square";
  const planning::Path track = h->OwnTrack(mine);
  ASSERT_GT(track.size(), 4u);
  // The square from the datum, then no flight back to the meeting point: it ends in the cell.
  EXPECT_TRUE(track.front().isApprox(h->datum_W()));
  for (const auto& p : track) EXPECT_TRUE(planning::Contains(mine.vertices_W, p)) << p.transpose();
  // No leg leaves the cell, nor runs along its edge: the square is as large as the cell holds.
  for (size_t k = 1; k < track.size(); ++k) {
    const auto in = planning::ClipSegment(mine.vertices_W, track[k - 1], track[k]);
    ASSERT_EQ(in.size(), 1u) << "leg " << k;
    EXPECT_NEAR((in[0].second - in[0].first).norm(), (track[k] - track[k - 1]).norm(), 1e-6);
  }
  EXPECT_TRUE(h->OwnTrack(mine).empty()) << "flown once; then the uncovered cells are swept";
  EXPECT_FALSE(HybridSearch::Build(Built(Area("hybrid", 3), 1).in).has_value());
}

}  // namespace
}  // namespace swarm::brain
