// A scenario agent's simulated airframe: placed on the scenario's terrain, idle, draining its
// battery through the avionics only; its spent pack swapped on its pad by the base's crew.
#include "swarm/mission/vehicle.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

namespace swarm::mission {
namespace {

TEST(SimulatedVehicleTest, IdleOnTheTerrainDrainsOnlyTheAvionics) {
  // Given agent 2 of the case study, whose start lies on a mountain's foot
  const Scenario s = testing::TestScenario("case_study.yaml");
  const AgentSpec& agent = *s.FindAgent(2);
  SimulatedVehicle v(s, agent);
  const double ground = physics::Terrain(s.terrain).Height(agent.start_W.head<2>());
  EXPECT_GT(ground, 0.5);
  // When a minute of mission time passes with the ESCs at idle, in the scenario's gusty wind
  EXPECT_EQ(v.AdvanceTo(60.0, 1000000), 60000);
  types::AgentState st;
  v.FillState(&st);
  // Then it has not moved off its spot, and only the avionics drew current
  EXPECT_EQ(st.mode, types::Mode::kIdle);
  EXPECT_NEAR(st.p_W.x(), agent.start_W.x(), 1e-12);
  EXPECT_NEAR(st.p_W.y(), agent.start_W.y(), 1e-12);
  EXPECT_NEAR(st.p_W.z(), ground, 1e-12);
  const physics::Airframe& a = v.quadrotor().airframe();
  EXPECT_NEAR(1.0 - st.battery_soc, a.avionics_current_a * 60.0 / 3600.0 / a.battery.capacity_ah,
              1e-9);
  EXPECT_GT(st.battery_voltage_v, 12.0);
}

TEST(SimulatedVehicleTest, AdvanceIsBoundedAndResumable) {
  const Scenario s = testing::TestScenario("small_3.yaml");
  SimulatedVehicle v(s, s.agents[0]);
  EXPECT_EQ(v.AdvanceTo(10.0, 500), 500);  // capped
  EXPECT_NEAR(v.time_s(), 0.5, 1e-9);
  EXPECT_EQ(v.AdvanceTo(1.0, 100000), 500);  // catches up
  EXPECT_EQ(v.AdvanceTo(1.0, 100000), 0);    // nothing left
}

// Idle on its pad until the pack is half spent (a leak), at the returned mission time.
double SpendHalfThePack(SimulatedVehicle* v) {
  physics::ActiveFaults leak;
  leak.battery_drain = 1e5;  // half the pack in a fraction of a second
  types::AgentState st;
  for (v->FillState(&st); st.battery_soc >= 0.5; v->FillState(&st)) {
    v->Step({1000.0, 1000.0, 1000.0, 1000.0}, leak);
  }
  return v->time_s();
}

double Soc(const SimulatedVehicle& v) {
  types::AgentState st;
  v.FillState(&st);
  return st.battery_soc;
}

TEST(SimulatedVehicleTest, TheCrewSwapsASpentPackOnItsPadOnceTheSwapTimeHasPassed) {
  Scenario s = testing::TestScenario("small_3.yaml");
  s.battery_swap_s = 30.0;
  SimulatedVehicle v(s, s.agents[0]);
  v.AdvanceTo(60.0, 1000000);
  EXPECT_EQ(v.packs_swapped(), 0) << "a full pack is not swapped";
  const double spent_at = SpendHalfThePack(&v);
  v.AdvanceTo(spent_at + 29.0, 1000000);
  EXPECT_LT(Soc(v), 0.5);
  EXPECT_EQ(v.packs_swapped(), 0);
  v.AdvanceTo(spent_at + 31.0, 1000000);
  EXPECT_GT(Soc(v), 0.999);
  EXPECT_EQ(v.packs_swapped(), 1);
  v.AdvanceTo(spent_at + 200.0, 1000000);
  EXPECT_EQ(v.packs_swapped(), 1);
}

TEST(SimulatedVehicleTest, WithoutACrewThePackItTookIsAllItHas) {
  const Scenario s = testing::TestScenario("small_3.yaml");
  ASSERT_EQ(s.battery_swap_s, 0.0);
  SimulatedVehicle v(s, s.agents[0]);
  const double spent_at = SpendHalfThePack(&v);
  v.AdvanceTo(spent_at + 600.0, 10000000);
  EXPECT_LT(Soc(v), 0.5);
  EXPECT_EQ(v.packs_swapped(), 0);
}

TEST(SimulatedVehicleTest, UnknownAirframeIsRefused) {
  Scenario s = testing::TestScenario("small_3.yaml");
  AgentSpec a = s.agents[0];
  a.airframe = "zeppelin";
  EXPECT_THROW(SimulatedVehicle(s, a), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::mission
