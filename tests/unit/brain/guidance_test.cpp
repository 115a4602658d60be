// Guidance: the path follower alone, and flown with the full physics and controller.
#include <gtest/gtest.h>

#include "swarm/brain/guidance.hpp"
#include "swarm/control/controller.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/mission/vehicle.hpp"
#include "swarm/physics/battery.hpp"
#include "swarm/planning/turns.hpp"

namespace swarm::brain {
namespace {

using types::Mode;

TEST(PathFollower, ReachesTheEndAtRestAndSlowsForCorners) {
  PathFollower f;
  f.Set({0, 0, 10}, {{{100, 0, 10}, 10.0, Mode::kSearch}, {{100, 100, 10}, 10.0, Mode::kSearch}});
  double t = 0.0, corner_speed = 1e9;
  control::FlatOutput sp;
  while (!f.Done() && t < 100.0) {
    sp = f.Step(f.reference(), 0.005, 0.0);  // a vehicle that is always on the reference
    if (sp.p_W.y() > 1e-9 && corner_speed > 1e8) corner_speed = sp.v_W.norm();  // just past it
    t += 0.005;
  }
  EXPECT_TRUE(f.Done());
  EXPECT_NEAR((f.reference() - Eigen::Vector3d(100, 100, 10)).norm(), 0.0, 1e-9);
  // Through the corner at the corner speed (one control step of acceleration after it).
  EXPECT_LE(corner_speed, GuidanceParams{}.corner_speed_m_s + GuidanceParams{}.accel_m_s2 * 0.005);
  // 200 m at 10 m/s with 3 m/s^2 ramps: 20 s plus about 3.3 s per stop.
  EXPECT_GT(t, 20.0);
  EXPECT_LT(t, 30.0);
}

TEST(PathFollower, TellsTheWayOnHeldOrMovingAndAtTheEndOfALeg) {
  PathFollower f;
  f.Set({0, 0, 0}, {{{0, 0, 20}, 5.0, Mode::kTakeoff}, {{100, 0, 20}, 10.0, Mode::kTransit}});
  EXPECT_TRUE(f.Onward().isApprox(Eigen::Vector3d(0, 0, 5))) << "at rest, the climb";
  while (f.reference().z() < 20.0 - 1e-6) f.Step(f.reference(), 0.01, 0.0);
  EXPECT_TRUE(f.Onward().isApprox(Eigen::Vector3d(10, 0, 0))) << "at the top, across";
  f.Stop();
  f.Hold(0.0);
  EXPECT_TRUE(f.Onward().isApprox(Eigen::Vector3d(10, 0, 0))) << "held there, still across";
  while (!f.Done()) f.Step(f.reference(), 0.01, 0.0);
  EXPECT_EQ(f.Onward(), Eigen::Vector3d::Zero()) << "done: nothing to fly";
}

// Two 300 m tracks 110 m apart at 10 m/s, joined by a U-turn of the radius the turn
// acceleration allows at that speed, sampled every 10 degrees.
std::vector<Leg> UTurnLegs(double z) {
  const double v = 10.0, r = v * v / GuidanceParams{}.turn_accel_m_s2;
  planning::TurnParams turns;
  turns.radius_m = r;
  const planning::Path joined =
      planning::JoinTracks({{0, 0}, {300, 0}, {300, 110}, {0, 110}}, turns);
  std::vector<Leg> legs;
  for (size_t i = 1; i < joined.size(); ++i) {
    legs.push_back({{joined[i].x(), joined[i].y(), z}, v, Mode::kSearch});
  }
  return legs;
}

TEST(PathFollower, FliesASampledTurnAtSpeedWithinTheTurnAcceleration) {
  // Given the U-turn's legs, flown by a vehicle that is always on the reference
  PathFollower f;
  f.Set({0, 0, 100}, UTurnLegs(100));
  double t = 0.0, min_turn_speed = 1e9, max_lateral = 0.0;
  while (!f.Done() && t < 200.0) {
    const control::FlatOutput sp = f.Step(f.reference(), 0.005, 0.0);
    t += 0.005;
    if (sp.p_W.x() > 300.0) {  // in the turn
      min_turn_speed = std::min(min_turn_speed, sp.v_W.norm());
      const Eigen::Vector3d u = sp.v_W.normalized();
      max_lateral = std::max(max_lateral, (sp.a_W - sp.a_W.dot(u) * u).norm());
    }
  }
  // Then the turn is flown at the cruise speed (to the rounding of its sampled radius)
  EXPECT_GT(min_turn_speed, 9.9);
  // with the centripetal acceleration fed forward, no more than the turn acceleration
  EXPECT_GT(max_lateral, 0.9 * GuidanceParams{}.turn_accel_m_s2);
  EXPECT_LT(max_lateral, 1.02 * GuidanceParams{}.turn_accel_m_s2);
  // and the whole flight takes its length at 10 m/s and one start and one stop: no more.
  double length = 0.0;
  Eigen::Vector3d at(0, 0, 100);
  for (const auto& l : UTurnLegs(100)) {
    length += (l.to_W - at).norm();
    at = l.to_W;
  }
  EXPECT_LT(t, length / 10.0 + 10.0 / GuidanceParams{}.accel_m_s2 + 0.5);
}

TEST(PathFollower, WaitsForAVehicleThatLags) {
  PathFollower f;
  f.Set({0, 0, 10}, {{{1000, 0, 10}, 10.0, Mode::kTransit}});
  for (int i = 0; i < 4000; ++i) f.Step({0, 0, 10}, 0.005, 0.0);  // the vehicle never moves
  // It brakes once it is max_lead ahead, so it stops within its braking distance beyond.
  EXPECT_LE(f.reference().x(), 2.0 * GuidanceParams{}.max_lead_m + 1.0);
  EXPECT_GE(f.reference().x(), GuidanceParams{}.max_lead_m);
}

TEST(PathFollower, DoesNotWaitForAVehicleTheWindHoldsOffToTheSide) {
  // Coming straight down over its base, the vehicle held 5.5 m downwind of the reference (a
  // wind at that height it cannot quite stem): the descent goes on, into weaker wind.
  PathFollower f;
  f.Set({0, 0, 400}, {{{0, 0, 30}, 3.0, Mode::kReturnToBase}});
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d ref = f.reference();
    f.Step({ref.x(), ref.y() - 5.5, ref.z()}, 0.005, 0.0);
  }
  EXPECT_LT(f.reference().z(), 400.0 - 50.0);
  // Blown three lead distances off, it waits.
  PathFollower g;
  g.Set({0, 0, 400}, {{{0, 0, 30}, 3.0, Mode::kReturnToBase}});
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d ref = g.reference();
    g.Step({ref.x(), ref.y() - 3.0 * GuidanceParams{}.max_lead_m - 1.0, ref.z()}, 0.005, 0.0);
  }
  EXPECT_GT(g.reference().z(), 400.0 - 1.0);
}

TEST(TransitLegs, ClimbOnTheWayOverOpenGroundAndOverAHill) {
  const physics::Terrain flat(std::vector<physics::TerrainPeak>{});
  // In the air: up 10 m, then a diagonal.
  auto legs = TransitLegs(flat, {0, 0, 20}, {500, 0, 100}, 20.0, 10.0, 3.0, Mode::kTransit);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_NEAR(legs[0].to_W.z(), 30.0, 1e-9);
  // From the ground (a departure): straight up to the level first, then across.
  legs = TransitLegs(flat, {0, 0, 0}, {500, 0, 100}, 20.0, 10.0, 3.0, Mode::kTransit);
  ASSERT_EQ(legs.size(), 3u);
  EXPECT_NEAR((legs[0].to_W - Eigen::Vector3d(0, 0, 100)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(legs[1].to_W.z(), 100.0, 1e-9);
  const physics::Terrain hill(std::vector<physics::TerrainPeak>{{{250, 0}, 150.0, 50.0, 50.0}});
  legs = TransitLegs(hill, {0, 0, 0}, {500, 0, 100}, 20.0, 10.0, 3.0, Mode::kTransit);
  ASSERT_EQ(legs.size(), 3u);  // up over the hill, across, down
  EXPECT_GE(legs[1].to_W.z(), 150.0 + 20.0 - 1e-6);
}

// The full loop: physics at 1 kHz, controller at 200 Hz, the follower as setpoint.
struct Flight {
  double time_s = 0.0;
  double max_error_m = 0.0;
};

Flight Fly(const std::vector<Leg>& legs, double limit_s) {
  mission::Scenario sc;
  sc.area_W = {{-100, -100}, {1100, -100}, {1100, 1100}, {-100, 1100}};
  mission::AgentSpec a;
  a.id = 1;
  a.start_W = {0, 0, 0};
  sc.agents.push_back(a);
  mission::SimulatedVehicle v(sc, a);
  control::FlightController c(v.quadrotor().airframe(), {});
  PathFollower f;
  f.Set(a.start_W, legs);
  Flight out;
  const physics::ActiveFaults none;
  control::FlatOutput sp;
  for (int k = 0; k < static_cast<int>(limit_s * 1000.0); ++k) {
    const auto& s = v.quadrotor().state();
    if (k % 5 == 0) {
      sp = f.Step(s.body.p_W, 0.005, 0.0);
      const auto& b = v.quadrotor().airframe().battery;
      c.Update(s.body, sp, physics::PackVoltage(b, s.battery, s.battery.current_a), 0.005);
      out.max_error_m = std::max(out.max_error_m, (s.body.p_W - sp.p_W).norm());
    }
    v.Step(c.output().pwm_us, none);
    if (f.Done() && (v.quadrotor().state().body.p_W - f.End()).norm() < 1.0) break;
  }
  out.time_s = v.time_s();
  return out;
}

TEST(GuidedFlight, TakesOffAndCruisesAtTheCommandedSpeed) {
  const Flight up = Fly({{{0, 0, 30}, 3.0, Mode::kTakeoff}}, 60.0);
  EXPECT_GT(up.time_s, 30.0 / 3.0);
  EXPECT_LT(up.time_s, 30.0 / 3.0 + 6.0);
  const Flight across =
      Fly({{{0, 0, 30}, 3.0, Mode::kTakeoff}, {{500, 0, 30}, 10.0, Mode::kTransit}}, 200.0);
  // 500 m at 10 m/s is 50 s; the climb and the ramps add about 20 s.
  EXPECT_LT(across.time_s, 50.0 + 25.0);
  EXPECT_LT(across.max_error_m, GuidanceParams{}.max_lead_m + 2.0);
}

TEST(GuidedFlight, FliesAUTurnAtSpeedCloseToItsReference) {
  // Up to 30 m, then the U-turn's tracks and turn at that height.
  std::vector<Leg> legs = {{{0, 0, 30}, 3.0, Mode::kTakeoff}};
  for (const auto& l : UTurnLegs(30)) legs.push_back(l);
  const Flight f = Fly(legs, 300.0);
  // 300 + 300 m of track and a turn of 20 pi + 70 m at 10 m/s, the climb and two ramps.
  EXPECT_LT(f.time_s, (600.0 + 20.0 * M_PI + 70.0) / 10.0 + 10.0 + 8.0);
  EXPECT_LT(f.max_error_m, GuidanceParams{}.max_lead_m + 2.0);
}

TEST(StepTowards, OnASlotMovingSlowerThanTheClosingSpeedItIsTheSlot) {
  const JoinLimits limits;
  Eigen::Vector3d ref(0, 0, 80);
  for (int k = 1; k <= 100; ++k) {
    const Eigen::Vector2d slot(0.1 * k, 0.0);  // 10 m/s at 0.01 s steps
    ref = StepTowards(ref, slot, 80.0, ref, 0.01, limits);
    EXPECT_NEAR((ref.head<2>() - slot).norm(), 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(ref.z(), 80.0);
  }
}

TEST(StepTowards, AFarSlotIsJoinedAtTheClosingSpeedNeverFarAheadOfTheVehicle) {
  JoinLimits limits;
  limits.speed_m_s = 15.0;
  const Eigen::Vector3d vehicle(0, 0, 80);
  const Eigen::Vector3d ref = StepTowards(vehicle, {500, 0}, 80.0, vehicle, 0.1, limits);
  EXPECT_NEAR(ref.x(), 1.5, 1e-9);  // 15 m/s for 0.1 s
  // The vehicle not following: the setpoint waits max_lead_m ahead of it.
  Eigen::Vector3d r = ref;
  for (int k = 0; k < 100; ++k) r = StepTowards(r, {500, 0}, 80.0, vehicle, 0.1, limits);
  EXPECT_NEAR(r.x(), limits.max_lead_m, 1e-9);
}

TEST(StepTowards, BelowTheLevelItClimbsFirstAndItComesDownAtTheDescentRate) {
  const JoinLimits limits;
  const Eigen::Vector3d low(0, 0, 80);
  // A peak on the way asks for 200 m: up the climb lead, and no move across.
  const Eigen::Vector3d up = StepTowards(low, {300, 0}, 200.0, low, 0.1, limits);
  EXPECT_DOUBLE_EQ(up.z(), 80.0 + limits.climb_lead_m);
  EXPECT_DOUBLE_EQ(up.x(), 0.0);
  // Near the level it moves across.
  const Eigen::Vector3d high(0, 0, 197);
  EXPECT_GT(StepTowards(high, {300, 0}, 200.0, high, 0.1, limits).x(), 0.0);
  // The peak passed, the level falls 100 m: the setpoint comes down at the descent rate.
  const Eigen::Vector3d over(0, 0, 200);
  const Eigen::Vector3d down = StepTowards(over, {300, 0}, 100.0, over, 0.1, limits);
  EXPECT_NEAR(down.z(), 200.0 - 0.1 * limits.descent_m_s, 1e-9);
}

}  // namespace
}  // namespace swarm::brain
