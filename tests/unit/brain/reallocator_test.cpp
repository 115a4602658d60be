// The re-allocation's clocks: orphans wait out their persistence unless their owners are long
// gone, a recently lost searcher keeps its cells, no quorum or the startup grace hands out
// nothing, an inherited allocation is re-issued under the new term, and a leaderless swarm's
// searchers take over only after leaderless_takeover_s; with nothing orphaned, an idle searcher
// takes a share of the busiest one's cells (where enabled).
#include "swarm/brain/reallocator.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace swarm::brain {
namespace {

using types::AgentId;

coordination::SearcherStatus Searcher(AgentId id, double x) {
  coordination::SearcherStatus s;
  s.id = id;
  s.p_W = {x, 50.0};
  return s;
}

// Three searchers share a 300 m x 100 m area under the leader 1's allocation of term 2.
struct Fixture {
  planning::CoverageGrid grid{{{0, 0}, {300, 0}, {300, 100}, {0, 100}}, 10.0};
  types::Allocation allocation =
      coordination::ComputeAllocation(grid,
                                      {Searcher(1, 50), Searcher(2, 150), Searcher(3, 250)},
                                      1,
                                      2,
                                      1,
                                      types::SearchPattern::kParallelTrack,
                                      0.0);
  std::vector<AgentId> owner = coordination::OwnerMap(allocation, grid);
  std::map<AgentId, coordination::MemberInfo> members;
  Reallocator reallocator{ReallocationParams{}};

  Fixture() {
    for (AgentId id : {AgentId{1}, AgentId{2}, AgentId{3}}) members[id].last_heard_s = 0.0;
  }
  // At protocol time p, with `available` the searchers that can take area.
  SwarmView At(double p, std::vector<AgentId> available) {
    SwarmView v;
    v.allocation = &allocation;
    v.owner = &owner;
    v.grid = &grid;
    v.members = &members;
    for (AgentId id : available) v.searchers.push_back(Searcher(id, 100.0 * id - 50.0));
    v.keeping = available;
    v.heard_alive = 3;
    v.quorum = 2;
    v.self = 1;
    v.term = 2;
    v.range_m = 1000.0;
    v.t = 10.0 * p;
    v.p = p;
    return v;
  }
  // Searcher 3 stops being available at protocol time p, still heard then.
  void ThreeDropsOutAt(double p) {
    members[1].last_heard_s = members[2].last_heard_s = members[3].last_heard_s = p;
    reallocator.Track({1, 2, 3}, {1, 2}, false, p);
  }
};

bool Owns(const types::Allocation& a, AgentId id) {
  for (const auto& s : a.assignments) {
    if (s.agent_id == id) return true;
  }
  return false;
}

TEST(Reallocator, OrphansWaitOutTheirPersistenceThenGoToTheAvailable) {
  Fixture f;
  // Given searcher 3 no longer available at 10 s, its last coverage perhaps still in flight
  f.ThreeDropsOutAt(10.0);
  // Then its cells wait the orphan persistence (0.3 s) from when the leader saw them
  EXPECT_FALSE(f.reallocator.LeaderStep(f.At(10.0, {1, 2})));
  EXPECT_FALSE(f.reallocator.LeaderStep(f.At(10.2, {1, 2})));
  const auto next = f.reallocator.LeaderStep(f.At(10.31, {1, 2}));
  ASSERT_TRUE(next);
  // And go to the two left, in the leader's term, one version on, stamped with mission time
  EXPECT_EQ(next->issuer_id, 1u);
  EXPECT_EQ(next->term, 2u);
  EXPECT_EQ(next->version, 2u);
  EXPECT_DOUBLE_EQ(next->mission_time_s, 103.1);
  EXPECT_TRUE(Owns(*next, 1) && Owns(*next, 2));
  EXPECT_FALSE(Owns(*next, 3));
}

TEST(Reallocator, TheCellsOfAnOwnerLongSilentGoAtOnce) {
  Fixture f;
  // Given searcher 3 silent for a second when the leader first sees its cells orphaned
  f.ThreeDropsOutAt(10.0);
  f.members[3].last_heard_s = 9.0;
  // Then nothing of it can still be in flight: its cells go at the first look
  EXPECT_TRUE(f.reallocator.LeaderStep(f.At(10.0, {1, 2})));
}

TEST(Reallocator, ASearcherUnavailableLongAgoHasItsCellsGoAtOnce) {
  Fixture f;
  // Given searcher 3 unavailable (heard, but going home) since 10 s, as every agent tracks
  f.ThreeDropsOutAt(10.0);
  f.reallocator.Track({1, 2, 3}, {1, 2}, false, 11.0);  // still unavailable: since 10 s
  f.members[3].last_heard_s = 11.0;
  // Then a leader that sees the orphans first at 11 s gives them out at once
  EXPECT_TRUE(f.reallocator.LeaderStep(f.At(11.0, {1, 2})));
}

TEST(Reallocator, ASearcherRecentlyLostWhileSearchingKeepsItsCells) {
  Fixture f;
  f.ThreeDropsOutAt(10.0);
  // Given searcher 3 lost by the transport only, recently and while searching
  SwarmView v = f.At(11.0, {1, 2});
  v.keeping = {1, 2, 3};
  // Then none of its cells is an orphan
  EXPECT_FALSE(f.reallocator.LeaderStep(v));
}

TEST(Reallocator, ALeaderThatHearsNoQuorumHandsOutNothingUntilItDoes) {
  Fixture f;
  f.ThreeDropsOutAt(10.0);
  EXPECT_FALSE(f.reallocator.LeaderStep(f.At(10.0, {1, 2})));  // the orphans' clock starts
  // Given the leader hearing nobody else (it may be the deposed one)
  SwarmView alone = f.At(10.5, {1, 2});
  alone.heard_alive = 1;
  // Then it hands out nothing, however long the orphans wait
  EXPECT_FALSE(f.reallocator.LeaderStep(alone));
  alone.p = 30.0;
  EXPECT_FALSE(f.reallocator.LeaderStep(alone));
  // And once it hears a quorum again, the cells of an owner unavailable that long go at once
  f.members[3].last_heard_s = 30.0;
  EXPECT_TRUE(f.reallocator.LeaderStep(f.At(30.0, {1, 2})));
}

TEST(Reallocator, DuringTheStartupGraceAnAgentNeverHeardIsNotTakenForDead) {
  Fixture f;
  f.members.erase(3);  // never heard: maybe still starting
  f.reallocator.Track({1, 2, 3}, {1, 2}, false, 0.0);
  SwarmView v = f.At(0.5, {1, 2});
  v.everyone_heard = false;
  EXPECT_FALSE(f.reallocator.LeaderStep(v));
  // After the grace (1 s), its cells are orphans like any other's
  v = f.At(1.5, {1, 2});
  v.everyone_heard = false;
  EXPECT_TRUE(f.reallocator.LeaderStep(v));  // unavailable since 0 s: long gone
}

TEST(Reallocator, ALeaderOfANewerTermReissuesAnInheritedAllocation) {
  Fixture f;
  // Given the allocation of term 2 held by the leader of term 3, nobody orphaned
  f.reallocator.Track({1, 2, 3}, {1, 2, 3}, false, 5.0);
  SwarmView v = f.At(5.0, {1, 2, 3});
  v.term = 3;
  const auto next = f.reallocator.LeaderStep(v);
  // Then it issues it again at once under its own term
  ASSERT_TRUE(next);
  EXPECT_EQ(next->term, 3u);
  EXPECT_EQ(next->version, 2u);
  // But the plan every agent computed alike (version 0) needs no re-issue, unless an alive
  // peer holds another one
  f.allocation.version = 0;
  EXPECT_FALSE(f.reallocator.LeaderStep(v));
  v.peers_disagree = true;
  EXPECT_TRUE(f.reallocator.LeaderStep(v));
}

TEST(Reallocator, ALeaderlessSwarmTakesOverOnlyAfterTheTakeoverTime) {
  Fixture f;
  f.reallocator.Track({1, 2, 3}, {1, 2}, true, 20.0);
  EXPECT_FALSE(f.reallocator.TakeoverDue(24.9));
  EXPECT_TRUE(f.reallocator.TakeoverDue(25.0));
  EXPECT_DOUBLE_EQ(f.reallocator.leaderless_for_s(25.0), 5.0);
  // The takeover is the allocation the leader would issue: the orphans among the available
  const auto local = f.reallocator.Takeover(f.At(25.0, {1, 2}));
  ASSERT_TRUE(local);
  EXPECT_FALSE(Owns(*local, 3));
  // Nothing to take over when nobody's cells are orphaned
  EXPECT_FALSE(f.reallocator.Takeover(f.At(25.0, {1, 2, 3})));
  // A leader heard again resets the clock
  f.reallocator.Track({1, 2, 3}, {1, 2}, false, 25.1);
  EXPECT_FALSE(f.reallocator.TakeoverDue(40.0));
  EXPECT_DOUBLE_EQ(f.reallocator.leaderless_for_s(40.0), 0.0);
}

TEST(Reallocator, AnIdleSearcherTakesAShareOfTheBusiestOnesCellsOnceIdleAWhile) {
  Fixture f;
  // Given searcher 3 done with its 100 m (and 2 with half of its own), nothing orphaned
  f.grid.RecordLook(planning::Rectangle({200, 0}, {300, 100}), 1.0);
  f.grid.RecordLook(planning::Rectangle({100, 0}, {150, 100}), 1.0);
  f.owner = coordination::OwnerMap(f.allocation, f.grid);
  // Then, off by default, nothing is handed out
  EXPECT_FALSE(f.reallocator.LeaderStep(f.At(10.0, {1, 2, 3})));
  // And with shares of 30 cells, 3 takes one of 1's hundred once idle the orphan persistence
  ReallocationParams params;
  params.rebalance_min_cells = 30;
  Reallocator sharing(params);
  EXPECT_FALSE(sharing.LeaderStep(f.At(10.0, {1, 2, 3})));
  EXPECT_FALSE(sharing.LeaderStep(f.At(10.2, {1, 2, 3})));
  const auto next = sharing.LeaderStep(f.At(10.31, {1, 2, 3}));
  ASSERT_TRUE(next.has_value());
  EXPECT_TRUE(sharing.shared_work());
  const auto owner = coordination::OwnerMap(*next, f.grid);
  int three = 0;
  for (int c : f.grid.UncoveredCells()) three += owner[static_cast<size_t>(c)] == 3;
  EXPECT_GE(three, 30);
  // And an orphan re-allocation is not a share of work
  f.allocation = *next;
  f.owner = owner;
  f.ThreeDropsOutAt(20.0);
  ASSERT_TRUE(sharing.LeaderStep(f.At(20.31, {1, 2})).has_value());
  EXPECT_FALSE(sharing.shared_work());
}

TEST(Reallocator, InvalidParamsAreRefusedNamingTheField) {
  ReallocationParams p;
  p.leaderless_takeover_s = 0.0;
  std::string error;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NE(error.find("leaderless_takeover_s"), std::string::npos);
  EXPECT_THROW(Reallocator{p}, std::invalid_argument);
}

}  // namespace
}  // namespace swarm::brain
