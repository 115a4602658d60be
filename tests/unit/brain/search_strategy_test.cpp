// The search strategies: the factory's choice, and distributed search's first allocation (every
// area cell owned once, by a searcher).
#include <gtest/gtest.h>

#include <set>

#include "strategy_fixture.hpp"
#include "swarm/brain/hybrid_search.hpp"
#include "swarm/brain/search_strategy.hpp"
#include "swarm/brain/squadron_search.hpp"

namespace swarm::brain {
namespace {

using testing::Area;
using testing::Built;
using testing::ExpectEveryCellOwnedOnce;

TEST(SearchStrategy, TheScenarioChoosesTheStrategyOnce) {
  Built d(Area("distributed"), 1), s(Area("squadron_decentralised"), 1),
      c(Area("squadron_centralised"), 1), h(Area("hybrid"), 1), f(Area("hybrid", 2), 1);
  EXPECT_NE(dynamic_cast<DistributedSearch*>(MakeSearchStrategy(d.in).get()), nullptr);
  EXPECT_NE(dynamic_cast<SquadronSearch*>(MakeSearchStrategy(s.in).get()), nullptr);
  EXPECT_NE(dynamic_cast<SquadronSearch*>(MakeSearchStrategy(c.in).get()), nullptr);
  EXPECT_NE(dynamic_cast<HybridSearch*>(MakeSearchStrategy(h.in).get()), nullptr);
  // Two meeting points for four searchers: no hybrid plan, distributed search instead.
  EXPECT_NE(dynamic_cast<DistributedSearch*>(MakeSearchStrategy(f.in).get()), nullptr);
}

TEST(DistributedSearch, EveryCellHasOneSearcherAndEverySearcherAShare) {
  Built d(Area("distributed"), 1);
  const auto a = DistributedSearch(d.in).Initial();
  EXPECT_EQ(a.version, 0u);
  EXPECT_EQ(a.assignments.size(), 4u);
  ExpectEveryCellOwnedOnce(a, d.grid);
  const Departure dep = DistributedSearch(d.in).Depart();
  EXPECT_EQ(dep.kind, Departure::Kind::kSweep);
}

}  // namespace
}  // namespace swarm::brain
