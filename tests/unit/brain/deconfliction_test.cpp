// Vertical conflict resolution: who climbs, how far, and when nobody does.
#include <gtest/gtest.h>

#include "swarm/brain/deconfliction.hpp"

namespace swarm::brain {
namespace {

const DeconflictionParams kParams;

TEST(ClimbToClear, TheHigherRankClimbsAboveACrossingPeerAndTheLowerDoesNot) {
  // Head on at 120 m and 123 m, 100 m apart, 10 m/s each: they would meet in 5 s.
  const Eigen::Vector3d a(0, 0, 123), va(10, 0, 0);
  const Eigen::Vector3d b(100, 0, 120), vb(-10, 0, 0);
  const double climb = ClimbToClear(a, va, 3, {{2, 1, b, vb}}, kParams);
  EXPECT_NEAR(climb, 120.0 + kParams.protect_v_m - 123.0, 1e-9);
  EXPECT_EQ(ClimbToClear(b, vb, 1, {{1, 3, a, va}}, kParams), 0.0) << "the lower rank holds";
}

TEST(ClimbToClear, NothingForTrafficThatPassesWideIsFarBelowOrBeyondTheHorizon) {
  const Eigen::Vector3d p(0, 0, 150), v(10, 0, 0);
  // Parallel, 20 m to the side.
  EXPECT_EQ(ClimbToClear(p, v, 5, {{1, 0, Eigen::Vector3d(0, 20, 150), v}}, kParams), 0.0);
  // Crossing right below, 30 m down.
  EXPECT_EQ(ClimbToClear(p, v, 5, {{1, 0, Eigen::Vector3d(50, 0, 120), -v}}, kParams), 0.0);
  // Head on but 400 m away: 20 s out, beyond the 8 s horizon.
  EXPECT_EQ(ClimbToClear(p, v, 5, {{1, 0, Eigen::Vector3d(400, 0, 150), -v}}, kParams), 0.0);
  // Diverging, already 10 m apart and opening.
  EXPECT_EQ(ClimbToClear(p, v, 5, {{1, 0, Eigen::Vector3d(-10, 0, 150), -v}}, kParams), 0.0);
}

TEST(ClimbToClear, APeerALayerBelowOnTheSameLineIsLeftAloneOneCloserIsNot) {
  // Both flying west along one line, the lower-ranked one 6 m below and 5 m behind: already
  // apart, and a climb would only put this one into the next layer up.
  const Eigen::Vector3d p(0, 0, 156), v(-10, 0, 0);
  EXPECT_EQ(ClimbToClear(p, v, 5, {{1, 4, Eigen::Vector3d(5, 0, 150), v}}, kParams), 0.0);
  // The same peer 3 m below: climbed above it to the protected distance.
  EXPECT_NEAR(ClimbToClear(p, v, 5, {{1, 4, Eigen::Vector3d(5, 0, 153), v}}, kParams),
              kParams.protect_v_m - 3.0, 1e-9);
  // A layer below but climbing towards this one: it comes closer than enough_v_m in time.
  EXPECT_GT(
      ClimbToClear(p, v, 5, {{1, 4, Eigen::Vector3d(5, 0, 150), Eigen::Vector3d(-10, 0, 1.0)}},
                   kParams),
      0.0);
}

TEST(ClimbToClear, ClearsTheHighestOfSeveralAndAPeerStillClimbingAndIsBounded) {
  const Eigen::Vector3d p(0, 0, 100), v = Eigen::Vector3d::Zero();  // hovering
  const std::vector<Traffic> traffic = {
      {1, 0, Eigen::Vector3d(3, 0, 104), Eigen::Vector3d(0, 0, 2)},  // climbing: 120 in 8 s
      {2, 1, Eigen::Vector3d(0, 4, 101), Eigen::Vector3d::Zero()},
  };
  EXPECT_NEAR(ClimbToClear(p, v, 4, traffic, kParams), 104.0 + 8 * 2.0 + kParams.protect_v_m - 100,
              1e-9);
  DeconflictionParams low = kParams;
  low.max_climb_m = 5.0;
  EXPECT_EQ(ClimbToClear(p, v, 4, traffic, low), 5.0);
}

TEST(ClimbToClear, APeerAboveThatCannotBeToppedBeforeTheConflictIsNotClimbedThrough) {
  // Descending to land at 185 m while a lower-ranked peer crosses over at 202.5 m, 20 m away at
  // 8.8 m/s: 2.3 s to the conflict, 27.5 m to climb. A climb met it at its level (1.9 m).
  const Eigen::Vector3d p(0, 0, 185), v(0, 0, -3);
  const Traffic over{1, 0, Eigen::Vector3d(20, 0, 202.5), Eigen::Vector3d(-8.8, 0, 0)};
  EXPECT_EQ(ClimbToClear(p, v, 5, {over}, kParams), 0.0);
  // The same peer 100 m away: 10.5 s to the conflict, beyond the horizon.
  Traffic far = over;
  far.p_W.x() = 100.0;
  EXPECT_EQ(ClimbToClear(p, v, 5, {far}, kParams), 0.0);
  // Hovering instead, the peer 60 m away and 4 m above: 5.9 s to the conflict, 14 m to climb,
  // which 5 m/s makes in time: it is flown.
  Traffic mid = over;
  mid.p_W.x() = 60.0;
  mid.p_W.z() = 189.0;
  EXPECT_NEAR(ClimbToClear(p, Eigen::Vector3d::Zero(), 5, {mid}, kParams), 14.0, 1e-9);
  // A peer 3 m below is climbed above as before.
  Traffic under = over;
  under.p_W.z() = 182.0;
  EXPECT_NEAR(ClimbToClear(p, Eigen::Vector3d::Zero(), 5, {under}, kParams), 7.0, 1e-9);
}

TEST(ClimbToClear, APeerThatStaysALayerAboveIsLeftAlone) {
  // A rescuer at 84 m head on with a searcher at 90 m, 100 m apart, 10 m/s each: a layer apart,
  // and a climb to 10 m above the searcher would cross its level as they meet.
  const Eigen::Vector3d p(0, 0, 84), v(10, 0, 0);
  const Traffic searcher{1, 0, Eigen::Vector3d(100, 0, 90), Eigen::Vector3d(-10, 0, 0)};
  EXPECT_EQ(ClimbToClear(p, v, 5, {searcher}, kParams), 0.0);
  // Far under it and hovering as it passes over: left alone too.
  Traffic high = searcher;
  high.p_W = Eigen::Vector3d(3, 0, 140);
  EXPECT_EQ(ClimbToClear(p, Eigen::Vector3d::Zero(), 5, {high}, kParams), 0.0);
  // 3 m above, passing over now: climbed above as before, to 10 m over it.
  Traffic near = high;
  near.p_W.z() = 87.0;
  EXPECT_NEAR(ClimbToClear(p, Eigen::Vector3d::Zero(), 5, {near}, kParams), 13.0, 1e-9);
}

TEST(ClimbToClear, AClimbForOnePeerStaysALayerUnderAnotherComingDownOntoTheWay) {
  // Giving way upwards to a searcher head on at its level, 50 m away, while another comes down
  // onto its base 40 m ahead from 24 m above: the climb for the first stops a layer under where
  // the second will be as they pass (a rescuer climbed into such a one over a row of bases and
  // passed 1.6 m from it).
  const Eigen::Vector3d p(0, 0, 76), v(10, 0, 0);
  const Traffic head_on{1, 1, Eigen::Vector3d(50, 0, 76), Eigen::Vector3d(-10, 0, 0)};
  EXPECT_NEAR(ClimbToClear(p, v, 5, {head_on}, kParams), kParams.protect_v_m, 1e-9);
  // Over its base 40 m ahead: within 8 m across from 3.2 s to 4.8 s, then 9.6 m above.
  const Traffic landing{2, 7, Eigen::Vector3d(40, 0, 100), Eigen::Vector3d(0, 0, -3)};
  EXPECT_NEAR(ClimbToClear(p, v, 5, {head_on, landing}, kParams), 9.6 - kParams.enough_v_m, 1e-9);
  // Alone, the landing one is left alone: it stays above.
  EXPECT_EQ(ClimbToClear(p, v, 5, {landing}, kParams), 0.0);
}

TEST(ClimbToClear, AClimbFlownOverAPeerIsHeldAsThePlanGoesDownUnderIt) {
  // Descending to land, its plan at 180.7 m and 15.8 m of give-way climb flown (196.5 m), while
  // a lower-ranked peer crosses over its base at 186.7 m, 14.8 m away at 10 m/s. From the plan
  // alone the peer is above and cannot be topped in time, and the climb was let go (4.5 m).
  const Eigen::Vector3d p(0, 0, 180.7), v(0, 0, -3);
  const Traffic crossing{1, 2, Eigen::Vector3d(14.8, 0, 186.7), Eigen::Vector3d(-10, 0, 0)};
  EXPECT_EQ(ClimbToClear(p, v, 3, {crossing}, kParams), 0.0) << "from the plan alone";
  const double climb = ClimbToClear(p, v, 3, {crossing}, kParams, 15.8);
  EXPECT_GE(p.z() + climb, crossing.p_W.z() + kParams.protect_v_m) << "held above it";
}

TEST(ClimbToClear, StaysUnderAHoverAboveThatSaysItSetsOffOverIt) {
  // Giving way upwards to a peer below, while one hovers 13.4 m above and 15 m aside, its plan
  // on across at 10 m/s: the climb stops enough_v_m under it.
  const Eigen::Vector3d p(0, 0, 245), v = Eigen::Vector3d::Zero();
  const Traffic below{1, 0, Eigen::Vector3d(3, 0, 244), Eigen::Vector3d::Zero()};
  Traffic hover{2, 1, Eigen::Vector3d(-15, 0, 258.4), Eigen::Vector3d::Zero()};
  EXPECT_NEAR(ClimbToClear(p, v, 5, {below, hover}, kParams), kParams.protect_v_m - 1.0, 1e-9)
      << "a hover that says nothing is no ceiling";
  hover.onward = Motion{hover.p_W, Eigen::Vector3d(10, 0, 0)};
  EXPECT_NEAR(ClimbToClear(p, v, 5, {below, hover}, kParams), 13.4 - kParams.enough_v_m, 1e-9);
}

TEST(ClimbToClear, StaysUnderOneHeardSettingOffBehindThatHasCaughtUpSince) {
  // Flying on at 5 m/s at 117 m and giving way upwards to a peer below ahead, while one 6 m
  // above was heard 5 s ago hovering 60 m behind, its plan on at 10 m/s: from where it was
  // heard it closes in 10 s (beyond the look-ahead); set off then, it is 10 m behind now.
  const Eigen::Vector3d p(0, 0, 117), v(-5, 0, 0);
  const Traffic below{1, 0, Eigen::Vector3d(-20, 0, 114), Eigen::Vector3d::Zero()};
  Traffic behind{2, 8, Eigen::Vector3d(60, 0, 123), Eigen::Vector3d::Zero(),
                 Motion{Eigen::Vector3d(60, 0, 123), Eigen::Vector3d(-10, 0, 0)}};
  EXPECT_NEAR(ClimbToClear(p, v, 5, {below, behind}, kParams), 7.0, 1e-9)
      << "heard just now: out of the look-ahead";
  behind.onward_age_s = 5.0;
  EXPECT_NEAR(ClimbToClear(p, v, 5, {below, behind}, kParams), 1.0, 1e-9)
      << "enough_v_m under where it would be now";
}

TEST(ClimbToClear, ACeilingSeenEitherWayTheAgentFliesCapsTheClimb) {
  // The plan flies on at 10 m/s, the vehicle lags at 2 m/s; one a layer above comes up from
  // behind at 10 m/s, 40 m back: in the look-ahead only as the vehicle flies.
  const Eigen::Vector3d p(0, 0, 117), plan_v(-10, 0, 0), flown_v(-2, 0, 0);
  const Traffic below{1, 0, Eigen::Vector3d(-20, 0, 114), Eigen::Vector3d(-2, 0, 0)};
  const Traffic behind{2, 8, Eigen::Vector3d(40, 0, 123), Eigen::Vector3d(-10, 0, 0)};
  EXPECT_NEAR(ClimbToClear(p, plan_v, 5, {below, behind}, kParams), 7.0, 1e-9);
  EXPECT_NEAR(ClimbToClear({{p, plan_v}, {p, flown_v}}, 5, {below, behind}, kParams), 1.0, 1e-9);
}

TEST(HoldForTraffic, AClimbWaitsForALowerRankAboutToPassOverButNotForAHigherOne) {
  // Climbing out of its base at 5 m/s, 215 m, while a peer 15 m aside crosses over at 220 m.
  const Eigen::Vector3d p(0, 0, 215), climb(0, 0, 5);
  const Traffic crossing{1, 3, Eigen::Vector3d(-15, 0, 220), Eigen::Vector3d(10, 0, 0)};
  EXPECT_TRUE(HoldForTraffic(p, climb, 5, {crossing}, kParams, 0.0, false));
  EXPECT_FALSE(HoldForTraffic(p, climb, 2, {crossing}, kParams, 0.0, false))
      << "a lower rank never waits for a higher one's crossing";
  // Far below it (40 m), the climb is done well before: on it goes.
  Traffic high = crossing;
  high.p_W.z() = 260.0;
  EXPECT_FALSE(HoldForTraffic(p, climb, 5, {high}, kParams, 0.0, false));
  // Going down, away from it, it goes on too.
  EXPECT_FALSE(HoldForTraffic(p, -climb, 5, {crossing}, kParams, 0.0, false));
  // Hovering where it was heard but saying it sets off across: waited for as well.
  Traffic hover{1, 3, Eigen::Vector3d(-15, 0, 220), Eigen::Vector3d::Zero()};
  EXPECT_FALSE(HoldForTraffic(p, climb, 5, {hover}, kParams, 0.0, false));
  hover.onward = Motion{hover.p_W, Eigen::Vector3d(10, 0, 0)};
  EXPECT_TRUE(HoldForTraffic(p, climb, 5, {hover}, kParams, 0.0, false));
}

TEST(HoldForTraffic, AClimbDoesNotWaitInTheLevelOfAnotherAboutToCrossIt) {
  // Climbing at 164 m under one about to cross over at 177 m, while another, lower-ranked,
  // hovers 1 m above, 45 m aside, saying it sets off across this one's base: waiting here would
  // be in that one's way.
  const Eigen::Vector3d p(0, 0, 164), climb(0, 0, 5);
  Traffic above{4, 3, Eigen::Vector3d(-15, 0, 177), Eigen::Vector3d::Zero()};
  above.onward = Motion{above.p_W, Eigen::Vector3d(10, 0, 0)};
  EXPECT_TRUE(HoldForTraffic(p, climb, 5, {above}, kParams, 0.0, false));
  Traffic level{2, 1, Eigen::Vector3d(-45, 0, 165), Eigen::Vector3d::Zero()};
  level.onward = Motion{level.p_W, Eigen::Vector3d(10, 0, 0)};
  EXPECT_FALSE(HoldForTraffic(p, climb, 5, {above, level}, kParams, 0.0, false));
  // That one 30 m down instead: waiting is clear of it.
  level.p_W.z() = level.onward->p_W.z() = 134.0;
  EXPECT_TRUE(HoldForTraffic(p, climb, 5, {above, level}, kParams, 0.0, false));
}

TEST(HoldForTraffic, SettingOffLevelWaitsForAClimbUnderItsWayOfAnyRank) {
  // At its level, 220 m, about to set off east at 10 m/s over a base 15 m away where a peer
  // climbs at 5 m/s, now at 210 m.
  const Eigen::Vector3d p(0, 0, 220), east(10, 0, 0);
  const Traffic climbing{1, 9, Eigen::Vector3d(15, 0, 210), Eigen::Vector3d(0, 0, 5)};
  EXPECT_TRUE(HoldForTraffic(p, east, 2, {climbing}, kParams, 0.0, true)) << "of any rank";
  EXPECT_FALSE(HoldForTraffic(p, east, 2, {climbing}, kParams, 0.0, false))
      << "under way already: giving way is the climbing one's (or a climb over it)";
  // The climb over and done (it hovers), or heading the other way: it sets off.
  Traffic hovering = climbing;
  hovering.v_W.setZero();
  EXPECT_FALSE(HoldForTraffic(p, east, 2, {hovering}, kParams, 0.0, true));
  EXPECT_FALSE(HoldForTraffic(p, -east, 2, {climbing}, kParams, 0.0, true));
  // 40 m down, it is still 20 m under as they pass.
  Traffic deep = climbing;
  deep.p_W.z() = 170.0;
  EXPECT_FALSE(HoldForTraffic(p, east, 2, {deep}, kParams, 0.0, true));
}

TEST(HoldForTraffic, SettingOffOnADescentWaitsForAFasterDescentOntoItsLevel) {
  // At 49 m, about to set off west at 8 m/s going down at 1 m/s, 16 m from a base where a
  // peer comes down at 3 m/s, now at 53 m: that one reaches its level as it passes.
  const Eigen::Vector3d p(0, 0, 49), west_down(-8, 0, -1);
  const Traffic landing{8, 9, Eigen::Vector3d(-16, 0, 53), Eigen::Vector3d(0, 0, -3)};
  EXPECT_TRUE(HoldForTraffic(p, west_down, 2, {landing}, kParams, 0.0, true));
  // That one 26 m up: still 20 m over it as they pass, it sets off.
  Traffic high = landing;
  high.p_W.z() = 75.0;
  EXPECT_FALSE(HoldForTraffic(p, west_down, 2, {high}, kParams, 0.0, true));
}

TEST(ClimbToClear, SaysWhenTrafficAboveLeavesNoRoomForTheClimbAConflictAheadNeeds) {
  // Level at 115 m at 10 m/s towards a lower-ranked peer 40 m ahead coming down at 3 m/s from
  // 126 m through this one's level: topping it would climb into it.
  const Eigen::Vector3d p(0, 0, 115), v(10, 0, 0);
  const Traffic descending{3, 2, Eigen::Vector3d(40, 0, 126), Eigen::Vector3d(0, 0, -3)};
  bool blocked = false;
  EXPECT_DOUBLE_EQ(ClimbToClear(p, v, 3, {descending}, kParams, 0.0, &blocked), 0.0);
  EXPECT_TRUE(blocked);
  // Hovering at 126 m instead, it stays a layer above through the pass: nothing to do.
  Traffic hovering = descending;
  hovering.v_W.setZero();
  EXPECT_DOUBLE_EQ(ClimbToClear(p, v, 3, {hovering}, kParams, 0.0, &blocked), 0.0);
  EXPECT_FALSE(blocked);
  // The same peer level with it: the climb over it is clear, so not blocked.
  Traffic level = hovering;
  level.p_W.z() = 115.0;
  EXPECT_GT(ClimbToClear(p, v, 3, {level}, kParams, 0.0, &blocked), 0.0);
  EXPECT_FALSE(blocked);
}

TEST(HoldForTraffic, SettingOffDownOntoOneHoldingItsLevelBelowWaitsForAnyRank) {
  // Over its base at 158 m, about to come down at 3 m/s; a peer of higher rank holds 149 m
  // 1.6 m across (a rescuer at a collection on the base).
  const Eigen::Vector3d p(0, 0, 158), down(0, 0, -3);
  Traffic below{17, 16, Eigen::Vector3d(1.3, 0.9, 149), Eigen::Vector3d::Zero()};
  EXPECT_TRUE(HoldForTraffic(p, down, 7, {below}, kParams, 0.0, true));
  EXPECT_FALSE(HoldForTraffic(p, down, 7, {below}, kParams, 0.0, false)) << "not setting off";
  below.p_W.x() = 10.0;
  EXPECT_FALSE(HoldForTraffic(p, down, 7, {below}, kParams, 0.0, true)) << "stood aside";
  // Still to come across at its level, 30 m off: going on down out of its level is better.
  const Traffic crossing{6, 16, Eigen::Vector3d(30, 0, 150), Eigen::Vector3d(-10, 0, 0)};
  EXPECT_FALSE(HoldForTraffic(Eigen::Vector3d(0, 0, 152), down, 7, {crossing}, kParams, 0.0, true));
}

TEST(StandAside, OffTheColumnOfALowerRankComingDownThroughItsLevel) {
  // Holding at 149 m, its plan to climb, 1.6 m across from a lower rank over it at 158 m that
  // says it comes down: no climb tops it, no wait lets it by.
  const Eigen::Vector3d p(1.3, 0.9, 149), up(0, 0, 5);
  const Eigen::Vector3d over(0, 0, 158);
  const Traffic landing{8, 7, over, Eigen::Vector3d::Zero(),
                        Motion{over, Eigen::Vector3d(0, 0, -3)}};
  const Eigen::Vector2d aside = StandAside(p, up, 16, {landing}, kParams, 0.0);
  const double clear = kParams.protect_h_m + kParams.aside_m;
  EXPECT_NEAR((p.head<2>() + aside - over.head<2>()).norm(), clear, 1e-9);
  EXPECT_GT(aside.dot(p.head<2>() - over.head<2>()), 0.0) << "away from it";
  // Straight under it: a way of its own rank's, the same every time.
  const Eigen::Vector3d under(0, 0, 149);
  const Eigen::Vector2d a = StandAside(under, up, 16, {landing}, kParams, 0.0);
  EXPECT_NEAR(a.norm(), clear, 1e-9);
  EXPECT_TRUE(a.isApprox(StandAside(under, up, 16, {landing}, kParams, 0.0)));
  EXPECT_FALSE(a.isApprox(StandAside(under, up, 15, {landing}, kParams, 0.0)));
}

TEST(StandAside, NotForAHigherRankOneBelowOnePassingOrAPlanOnTheMove) {
  const Eigen::Vector3d p(1.3, 0.9, 149), up(0, 0, 5);
  const Eigen::Vector3d over(0, 0, 158);
  const Traffic landing{8, 7, over, Eigen::Vector3d::Zero(),
                        Motion{over, Eigen::Vector3d(0, 0, -3)}};
  EXPECT_TRUE(StandAside(p, up, 5, {landing}, kParams, 0.0).isZero()) << "it stands aside";
  Traffic below = landing;
  below.p_W.z() = 140.0;
  below.onward = Motion{below.p_W, Eigen::Vector3d(0, 0, 3)};
  EXPECT_TRUE(StandAside(p, up, 16, {below}, kParams, 0.0).isZero()) << "a climb tops it";
  const Traffic passing{8, 7, over, Eigen::Vector3d(10, 0, -1)};
  EXPECT_TRUE(StandAside(p, up, 16, {passing}, kParams, 0.0).isZero()) << "it goes by";
  EXPECT_TRUE(StandAside(p, Eigen::Vector3d(10, 0, 5), 16, {landing}, kParams, 0.0).isZero())
      << "it flies out of the column anyway";
  const Traffic high{8, 7, Eigen::Vector3d(0, 0, 190), Eigen::Vector3d::Zero()};
  EXPECT_TRUE(StandAside(p, Eigen::Vector3d::Zero(), 16, {high}, kParams, 0.0).isZero())
      << "holding, well under one holding";
}

TEST(DeconflictionParams, AreValidated) {
  std::string error;
  EXPECT_TRUE(DeconflictionParams{}.IsValid(&error)) << error;
  DeconflictionParams p;
  p.climb_rate_m_s = 0.0;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NE(error.find("climb_rate_m_s"), std::string::npos);
  p = {};
  p.enough_v_m = 20.0;
  EXPECT_FALSE(p.IsValid(&error));
  p = {};
  p.aside_speed_m_s = 0.0;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NE(error.find("aside_speed_m_s"), std::string::npos);
}

}  // namespace
}  // namespace swarm::brain
