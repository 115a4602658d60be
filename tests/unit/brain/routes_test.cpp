// The ways an agent flies: altitude layers unique in the swarm, a band per role; the way home
// over the approach point at a level of the lattice; a rescue at a fixed level or the lowest
// the terrain allows, down to the delivery height on a glide; the search level over the
// terrain; params refused by name.
#include "swarm/brain/routes.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/fixtures.hpp"

namespace swarm::brain {
namespace {

using types::Mode;

TEST(Layers, AreUniqueInTheSwarmAndEachRoleHoldsOneBand) {
  auto sc = testing::TestScenario("case_study.yaml");  // searchers 1-5, rescuers 6-11 higher
  std::set<int> searchers, rescuers;
  for (const auto& a : sc.agents) {
    (a.role == types::Role::kSearch ? searchers : rescuers).insert(LayerRank(sc, a.id));
  }
  EXPECT_EQ(searchers, (std::set<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(rescuers, (std::set<int>{5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(LayerRank(sc, 6), 5) << "the first rescuer is above the last searcher";

  sc.rescue_height_m = sc.search_height_m - 30.0;  // rescuers lower: they take the first band
  EXPECT_EQ(LayerRank(sc, 6), 0);
  EXPECT_EQ(LayerRank(sc, 11), 5);
  EXPECT_EQ(LayerRank(sc, 1), 6);
  EXPECT_EQ(LayerRank(sc, 5), 10);
}

// small_3: three searchers on a row of bases along x at y = 5, the area north of it, flat.
struct SmallThree {
  mission::Scenario sc = testing::TestScenario("small_3.yaml");
  Routes second{sc, 2, RouteParams{}};  // rank 1: one layer (6 m) up
};

TEST(Routes, TheLevelsAreTheAgentsLayerAboveTheSearchHeightAStackApart) {
  SmallThree f;
  EXPECT_DOUBLE_EQ(f.second.layer_m(), 6.0);
  EXPECT_DOUBLE_EQ(f.second.lattice().offset_m, 50.0 + 6.0);
  EXPECT_DOUBLE_EQ(f.second.lattice().period_m, 3 * 6.0);
  EXPECT_DOUBLE_EQ(f.second.SearchLevel({100, 100}), 56.0) << "flat: the search height, its layer";
}

TEST(Routes, AgentsTurnInAcrossTheirRowOfBases) {
  SmallThree f;
  // The bases lie along x: every approach is across the row, on the area's side, 15 m beyond.
  EXPECT_TRUE(f.second.approach_W().isApprox(Eigen::Vector2d(150, 20)))
      << f.second.approach_W().transpose();
  const Routes first(f.sc, 1, RouteParams{});
  EXPECT_TRUE(first.approach_W().isApprox(Eigen::Vector2d(140, 20)));
}

TEST(Routes, TheWayHomeClimbsToALatticeLevelTurnsInOverTheApproachAndDescends) {
  SmallThree f;
  const Eigen::Vector3d from(100, 250, 40);
  const auto legs = f.second.Home(from);
  ASSERT_EQ(legs.size(), 4u);
  const double level = legs[0].to_W.z();
  EXPECT_DOUBLE_EQ(level, 56.0) << "the lowest level of its lattice clears the flat ground";
  EXPECT_TRUE(legs[0].to_W.head<2>().isApprox(from.head<2>())) << "straight up first";
  EXPECT_TRUE(legs[1].to_W.isApprox(Eigen::Vector3d(150, 20, level)));
  EXPECT_TRUE(legs[2].to_W.isApprox(Eigen::Vector3d(150, 5, level)));
  EXPECT_TRUE(legs[3].to_W.isApprox(Eigen::Vector3d(150, 5, 3.0))) << "down over its base";
  for (const auto& l : legs) EXPECT_EQ(l.mode, Mode::kReturnToBase);
  // From above the level it comes straight down to it before it crosses: no descent on the
  // way through the levels of others.
  const auto high = f.second.Home({100, 250, 80});
  ASSERT_EQ(high.size(), 4u);
  EXPECT_TRUE(high[0].to_W.isApprox(Eigen::Vector3d(100, 250, level)));
  EXPECT_DOUBLE_EQ(high[0].speed_m_s, RouteParams{}.descent_rate_m_s);
  EXPECT_EQ(f.second.Home({100, 250, level + 0.2}).size(), 3u) << "at its level: across at once";
}

TEST(Routes, ARescuerComesHomeOnItsLayerAboveEverySearchersNotAtItsRescueLevel) {
  // Agent 3 a rescuer: its layer (rank 2, 12 m) above both searchers' (0 and 6 m).
  SmallThree f;
  f.sc.agents[2].role = types::Role::kRescue;
  const Routes rescuer(f.sc, 3, RouteParams{});
  const Routes searcher(f.sc, 2, RouteParams{});
  const Eigen::Vector3d from(100, 250, 30);
  EXPECT_DOUBLE_EQ(rescuer.RescueLevel(from.head<2>(), {160, 5}), 26.0) << "out low, by the ground";
  const auto home = rescuer.Home(from);
  ASSERT_FALSE(home.empty());
  EXPECT_DOUBLE_EQ(home[0].to_W.z(), 62.0);
  // Over the row of bases it is above any searcher climbing from or coming down to its own:
  // coming home at 26 m, such a rescuer crossed under them (4.5 m, fuzz seed 74).
  EXPECT_GT(home[0].to_W.z(), searcher.Home(from)[0].to_W.z());
}

TEST(Routes, AFixedLevelRescueFliesAtItsLevelAndComesDownToTheDeliveryHeight) {
  SmallThree f;
  f.sc.rescue_fixed_level = true;
  const Routes second(f.sc, 2, RouteParams{});
  types::RescueTask task;
  task.center_W = {200, 200};
  const auto legs = second.Rescue(task, {150, 5, 0}, /*flown=*/false);
  ASSERT_EQ(legs.size(), 3u);
  const double level = second.RescueLevel({150, 5}, task.center_W);
  EXPECT_DOUBLE_EQ(level, f.sc.rescue_height_m + 6.0);
  EXPECT_EQ(legs[0].mode, Mode::kTakeoff) << "from the ground: a take-off";
  EXPECT_TRUE(legs[1].to_W.isApprox(Eigen::Vector3d(200, 200, level)));
  EXPECT_TRUE(legs[2].to_W.isApprox(Eigen::Vector3d(200, 200, RouteParams{}.delivery_height_m)));
  EXPECT_EQ(second.Rescue(task, {150, 5, 30}, true)[0].mode, Mode::kRescue);
}

// The vertical speed of each leg from `from` on: no descent faster than the descent rate.
double FastestDescent(const Eigen::Vector3d& from, const std::vector<Leg>& legs) {
  double fastest = 0.0;
  Eigen::Vector3d at = from;
  for (const auto& l : legs) {
    const Eigen::Vector3d d = l.to_W - at;
    if (d.z() < 0.0) fastest = std::max(fastest, -d.z() / d.norm() * l.speed_m_s);
    at = l.to_W;
  }
  return fastest;
}

TEST(Routes, ARescueByTheTerrainFliesALatticeLevelALayerOverTheDropAndGlidesDown) {
  SmallThree f;
  const RouteParams p;
  types::RescueTask task;
  task.center_W = {200, 200};
  // Flat: a layer over the delivery height (26 m) at least; the lattice (56 + 18 k) gives 38.
  const double level = f.second.RescueLevel({150, 5}, task.center_W);
  EXPECT_DOUBLE_EQ(level, 38.0);
  const Eigen::Vector3d base(150, 5, 0);
  const auto legs = f.second.Rescue(task, base, /*flown=*/false);
  ASSERT_EQ(legs.size(), 3u);
  EXPECT_TRUE(legs[0].to_W.isApprox(Eigen::Vector3d(150, 5, level))) << "straight up first";
  // Across, then a glide at the descent rate's slope: (38 - 20) m down over 60 m.
  const Eigen::Vector2d glide_start = legs[1].to_W.head<2>();
  EXPECT_DOUBLE_EQ(legs[1].to_W.z(), level);
  EXPECT_NEAR((glide_start - task.center_W).norm(), 18.0 * p.cruise_speed_m_s / p.descent_rate_m_s,
              1e-9);
  EXPECT_TRUE(legs[2].to_W.isApprox(Eigen::Vector3d(200, 200, p.delivery_height_m)));
  EXPECT_LE(FastestDescent(base, legs), p.descent_rate_m_s + 1e-9);
  // From a delivery 14 m away: the glide is steeper, so flown slower.
  const Eigen::Vector3d near(190, 190, p.delivery_height_m);
  const auto hop = f.second.Rescue(task, near, true);
  ASSERT_EQ(hop.size(), 2u);
  EXPECT_NEAR(FastestDescent(near, hop), p.descent_rate_m_s, 1e-9);
}

TEST(Routes, ARescueByTheTerrainClearsAHillOnTheWayAndComesStraightDownBesideOne) {
  SmallThree f;
  f.sc.terrain = {{{200, 100}, 60.0, 30.0, 30.0}};  // a 60 m hill on the way
  const Routes second(f.sc, 2, RouteParams{});
  types::RescueTask task;
  task.center_W = {250, 200};
  const double level = second.RescueLevel({150, 5}, task.center_W);
  EXPECT_GE(level, physics::Terrain(f.sc.terrain).Height({200, 100}) + 26.0 - 1e-9);
  EXPECT_DOUBLE_EQ(std::fmod(level - second.lattice().offset_m + 10 * 18.0, 18.0), 0.0)
      << "a level of its lattice";
  // The collection at the hill's foot: the glide would pass too low over it; straight down.
  task.center_W = {200, 140};
  const auto legs = second.Rescue(task, {150, 5, 0}, false);
  ASSERT_EQ(legs.size(), 3u);
  EXPECT_TRUE(legs[1].to_W.head<2>().isApprox(task.center_W));
  EXPECT_TRUE(legs[2].to_W.head<2>().isApprox(task.center_W));
}

TEST(Routes, ATrackIsFlownAtTheSearchLevelAfterATransit) {
  SmallThree f;
  const auto legs = f.second.Track({{50, 50}, {50, 250}}, {150, 5, 0}, /*flown=*/false);
  ASSERT_GE(legs.size(), 3u);
  EXPECT_EQ(legs.front().mode, Mode::kTakeoff);
  EXPECT_TRUE(legs.back().to_W.isApprox(Eigen::Vector3d(50, 250, 56.0)));
  EXPECT_EQ(legs.back().mode, Mode::kSearch);
  // The track's legs are re-sampled every terrain step (20 m): 200 m in 10 legs.
  int search = 0;
  for (const auto& l : legs) search += l.mode == Mode::kSearch;
  EXPECT_EQ(search, 10);
}

TEST(Routes, InvalidParamsAreRefusedNamingTheField) {
  SmallThree f;
  RouteParams p;
  p.cruise_speed_m_s = 0.0;
  std::string error;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NE(error.find("cruise_speed_m_s"), std::string::npos);
  EXPECT_THROW(Routes(f.sc, 2, p), std::invalid_argument);
  EXPECT_THROW(Routes(f.sc, 99, RouteParams{}), std::invalid_argument) << "not in the scenario";
}

}  // namespace
}  // namespace swarm::brain
