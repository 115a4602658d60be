// What the swarm could have swept: cells within camera reach of reported flights pass, cells no
// camera reached are held until a second agent or the leader confirms them.
#include "swarm/brain/sweep_bound.hpp"

#include <algorithm>

#include <gtest/gtest.h>

namespace swarm::brain {
namespace {

// A 500 m x 100 m area of 10 m cells over flat ground.
struct Fixture {
  planning::CoverageGrid grid{planning::Rectangle({0, 0}, {500, 100}), 10.0};
  physics::Terrain flat;
  SweepBound bound{grid, flat};

  // A claim of every cell, from `agent`.
  types::CoverageState All(types::AgentId agent) const {
    types::CoverageState c;
    c.agent_id = agent;
    c.cols = static_cast<std::uint32_t>(grid.cols());
    c.rows = static_cast<std::uint32_t>(grid.rows());
    c.cell_size_m = grid.cell_m();
    c.swept_bits.assign(grid.bits().size(), 0xff);
    return c;
  }
  int Cell(double x, double y) const { return grid.CellAt({x, y}); }
};

TEST(SweepBound, AFlightBetweenTwoStatesWitnessesItsWholeCorridor) {
  Fixture f;
  // Given an agent at 50 m that flew from x = 50 to x = 250 in 20 s (10 m/s)
  f.bound.Witness(2, {50, 50, 50}, 10.0);
  f.bound.Witness(2, {250, 50, 50}, 30.0);
  // Then cells along the way and within reach of it pass, cells far from it do not
  EXPECT_TRUE(f.bound.Reachable(f.Cell(150, 50)));
  EXPECT_TRUE(f.bound.Reachable(f.Cell(150, 95)));
  EXPECT_FALSE(f.bound.Reachable(f.Cell(450, 50)));
  // And a claim of everything keeps only those cells
  types::CoverageState c = f.All(2);
  const auto v = f.bound.Bound(&c, std::vector<std::uint8_t>(c.swept_bits.size(), 0), false);
  EXPECT_GT(v.dropped, 0u);
  EXPECT_EQ(v.confirmed, 0u);
  auto swept = [&](int cell) { return (c.swept_bits[cell / 8] >> (cell % 8)) & 1u; };
  EXPECT_TRUE(swept(f.Cell(150, 50)));
  EXPECT_FALSE(swept(f.Cell(450, 50)));
}

TEST(SweepBound, AJumpFasterThanAnyAirframeWitnessesOnlyItsEnds) {
  Fixture f;
  // Given states 400 m apart, 1 s apart
  f.bound.Witness(3, {20, 50, 20}, 5.0);
  f.bound.Witness(3, {480, 50, 20}, 6.0);
  // Then the middle was never under its camera
  EXPECT_TRUE(f.bound.Reachable(f.Cell(20, 50)));
  EXPECT_TRUE(f.bound.Reachable(f.Cell(480, 50)));
  EXPECT_FALSE(f.bound.Reachable(f.Cell(250, 50)));
}

TEST(SweepBound, CellsTheCallerKnowsAreNotJudgedAndOthersAreHeldUntilConfirmed) {
  Fixture f;
  types::CoverageState c = f.All(4);
  // Given a caller that already holds every cell: nothing to judge
  std::vector<std::uint8_t> known(c.swept_bits.size(), 0xff);
  auto v = f.bound.Bound(&c, known, false);
  EXPECT_EQ(v.dropped, 0u);
  EXPECT_EQ(f.bound.held(), 0u);
  // Given one that holds none: all are held, and agent 4 cannot confirm its own claim
  known.assign(known.size(), 0);
  c = f.All(4);
  v = f.bound.Bound(&c, known, false);
  EXPECT_EQ(v.dropped, static_cast<std::size_t>(f.grid.CellCount()));
  c = f.All(4);
  EXPECT_EQ(f.bound.Bound(&c, known, false).confirmed, 0u);
  // When agent 5 claims them too, they are taken
  c = f.All(5);
  v = f.bound.Bound(&c, known, false);
  EXPECT_EQ(v.confirmed, static_cast<std::size_t>(f.grid.CellCount()));
  EXPECT_EQ(f.bound.held(), 0u);
}

TEST(SweepBound, ACellClaimedAheadOfTheCameraIsTakenOnceAStatePutsTheCameraWithinReach) {
  Fixture f;
  auto in = [](const std::vector<std::uint8_t>& bits, int cell) {
    return !bits.empty() && ((bits[cell / 8] >> (cell % 8)) & 1u);
  };
  // Given an agent at 50 m at x = 50, claiming every cell (its sweep, or a forgery)
  EXPECT_TRUE(f.bound.Witness(2, {50, 50, 50}, 10.0).empty());
  types::CoverageState c = f.All(2);
  const std::vector<std::uint8_t> none(c.swept_bits.size(), 0);
  f.bound.Bound(&c, none, false);
  const int ahead = f.Cell(200, 50), far = f.Cell(450, 50);
  EXPECT_FALSE(f.bound.Reachable(ahead));
  EXPECT_EQ(f.bound.held(), static_cast<std::size_t>(f.grid.CellCount()) -
                                static_cast<std::size_t>(std::count_if(
                                    f.grid.AreaCells().begin(), f.grid.AreaCells().end(),
                                    [&](int k) { return f.bound.Reachable(k); })));
  // When its next state puts the camera over x = 200, the cells there are taken, not the far ones
  const auto taken = f.bound.Witness(2, {200, 50, 50}, 25.0);
  EXPECT_TRUE(in(taken, ahead));
  EXPECT_FALSE(in(taken, far));
  EXPECT_TRUE(in(taken, f.Cell(200, 95)));
  // And each is taken once: a second witness over the same ground takes nothing again
  EXPECT_TRUE(f.bound.Witness(3, {200, 50, 50}, 25.0).empty());
  // While the far cells stay held for a camera, a second agent, or the leader
  EXPECT_FALSE(f.bound.Reachable(far));
  EXPECT_GT(f.bound.held(), 0u);
}

TEST(SweepBound, TheLeadersClaimIsTakenAtOnce) {
  Fixture f;
  types::CoverageState c = f.All(1);
  const auto v = f.bound.Bound(&c, std::vector<std::uint8_t>(c.swept_bits.size(), 0), true);
  EXPECT_EQ(v.dropped, 0u);
  EXPECT_EQ(v.confirmed, static_cast<std::size_t>(f.grid.CellCount()));
}

TEST(SweepBound, ParamsAreValidatedWhereAccepted) {
  planning::CoverageGrid grid(planning::Rectangle({0, 0}, {100, 100}), 10.0);
  SweepBoundParams p;
  p.max_speed_m_s = 0.0;
  EXPECT_THROW(SweepBound(grid, physics::Terrain{}, p), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::brain
