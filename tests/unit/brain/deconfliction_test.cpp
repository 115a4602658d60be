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

}  // namespace
}  // namespace swarm::brain
