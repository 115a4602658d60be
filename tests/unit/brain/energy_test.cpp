// The energy to get home: flight time against the forecast wind, the charge it takes, and the
// drain learnt from the battery's readings.
#include "swarm/brain/energy.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "swarm/physics/battery.hpp"

namespace swarm::brain {
namespace {

physics::WindParams FromNorth(double w20) {
  physics::WindParams w;
  w.speed_20ft_m_s = w20;
  w.from_direction_deg = 0.0;  // blows towards the south (-y)
  return w;
}

// Power relative to hover at an airspeed, for the thesis airframe (its body drag over weight).
double Power(double airspeed) {
  const physics::Airframe a = physics::ThesisAirframe();
  const double k = 0.5 * a.air_density_kg_m3 * a.body_drag_coefficient * a.body_drag_area_m2 /
                   (a.mass_kg * physics::kGravity);
  const double d = k * airspeed * airspeed;
  return std::pow(1.0 + d * d, 0.75);
}

TEST(EnergyReserve, AFlightIntoTheWindCostsMoreThanDownwind) {
  const physics::Airframe thesis = physics::ThesisAirframe();
  const EnergyReserve calm({}, FromNorth(0.0), thesis, 10.0, 5.0, 3.0);
  // 1 km north at 100 m, then 50 m down: 100 s + 50 / 3 s.
  const std::vector<Eigen::Vector3d> north = {{0, 0, 100}, {0, 1000, 100}, {0, 1000, 50}};
  EXPECT_NEAR(calm.FlightTimeS(north, 0.0), 100.0 + 50.0 / 3.0, 1e-9);
  const EnergyReserve windy({}, FromNorth(3.0), thesis, 10.0, 5.0, 3.0);
  const double w = physics::WindModel(FromNorth(3.0), 0).MeanAt(100.0).norm();
  ASSERT_LT(10.0 + w, physics::MaxLevelAirspeed(thesis));  // the cruise holds both ways
  const std::vector<Eigen::Vector3d> up = {{0, 0, 100}, {0, 1000, 100}};
  const std::vector<Eigen::Vector3d> down = {{0, 1000, 100}, {0, 0, 100}};
  // Into the wind the airspeed is v + w, downwind v - w; priced against the mean v^2 + w^2.
  const double mean = Power(std::sqrt(100.0 + w * w));
  EXPECT_NEAR(windy.FlightTimeS(up, 0.0), 100.0 * Power(10 + w) / mean, 1e-6);
  EXPECT_NEAR(windy.FlightTimeS(down, 0.0), 100.0 * Power(10 - w) / mean, 1e-6);
  EXPECT_GT(windy.FlightTimeS(up, 0.0), calm.FlightTimeS(up, 0.0));
  EXPECT_LT(windy.FlightTimeS(down, 0.0), calm.FlightTimeS(down, 0.0));
  // Hover dominates this airframe's power: downwind is cheaper, but not by much.
  EXPECT_GT(windy.FlightTimeS(down, 0.0), 0.9 * calm.FlightTimeS(down, 0.0));
  EXPECT_TRUE(std::isinf(windy.SocFor(std::numeric_limits<double>::infinity(), 0.5)));
}

TEST(EnergyReserve, IntoAWindNearTheTopAirspeedTheGroundSpeedIsWhatIsLeft) {
  // The mean wind at 100 m from W20 = 6: about 10.6 m/s from the north.
  const physics::Airframe thesis = physics::ThesisAirframe();
  const double top = physics::MaxLevelAirspeed(thesis);
  const double w = physics::WindModel(FromNorth(6.0), 0).MeanAt(100.0).norm();
  ASSERT_GT(10.0 + w, top);
  const EnergyReserve e({}, FromNorth(6.0), thesis, 10.0, 5.0, 3.0);
  const std::vector<Eigen::Vector3d> north = {{0, 0, 100}, {0, 1000, 100}};
  const std::vector<Eigen::Vector3d> south = {{0, 1000, 100}, {0, 0, 100}};
  // Northward the ground speed is top - w (not the cruise 10 m/s), at airspeed top.
  const double mean = Power(std::sqrt(100.0 + w * w));
  EXPECT_NEAR(e.FlightTimeS(north, 0.0), 1000.0 / (top - w) * Power(top) / mean, 1e-6);
  // Downwind the cruise holds.
  EXPECT_NEAR(e.FlightTimeS(south, 0.0), 100.0 * Power(10 - w) / mean, 1e-6);
  // Across the wind there is room for the cruise speed.
  const std::vector<Eigen::Vector3d> east = {{0, 0, 100}, {1000, 0, 100}};
  ASSERT_GT(std::sqrt(top * top - w * w), 10.0);
  EXPECT_NEAR(e.FlightTimeS(east, 0.0), 100.0 * Power(std::sqrt(100.0 + w * w)) / mean, 1e-6);
  // A draggier airframe whose top airspeed is below the wind cannot get home into it.
  physics::Airframe draggy = thesis;
  draggy.body_drag_area_m2 *= 4.0;
  ASSERT_LT(physics::MaxLevelAirspeed(draggy), w);
  const EnergyReserve slow({}, FromNorth(6.0), draggy, 10.0, 5.0, 3.0);
  EXPECT_TRUE(std::isinf(slow.FlightTimeS(north, 0.0)));
  EXPECT_TRUE(std::isinf(slow.FlightTimeS(east, 0.0)));
  EXPECT_TRUE(std::isfinite(slow.FlightTimeS(south, 0.0)));
}

TEST(EnergyReserve, TheDrainIsLearntInFlightAndTheChargeCoversMarginAndFloor) {
  EnergyParams p;
  EnergyReserve e(p, FromNorth(0.0), physics::ThesisAirframe(), 10.0, 5.0, 3.0);
  // Before a reading: the initial drain, at the nominal 3.7 V a cell (a charge of 80 %).
  EXPECT_NEAR(e.drain_per_s(0.8), p.initial_drain_per_s, 1e-6);
  // Ten minutes at 0.05 % a second, from 90 % down to 60 %: the flat middle of the curve.
  for (int k = 0; k <= 600; ++k) e.Observe(k, 0.9 - 0.0005 * k, true);
  EXPECT_NEAR(e.drain_per_s(0.6), 0.0005, 2e-5);
  // On the ground nothing is learnt.
  for (int k = 601; k <= 700; ++k) e.Observe(k, 0.5, false);
  EXPECT_NEAR(e.drain_per_s(0.6), 0.0005, 2e-5);
  // Near the flat middle a short flight costs the drain times the flight, landing and margin.
  EXPECT_NEAR(e.SocFor(100.0, 0.6) - p.floor_soc,
              e.drain_per_s(0.6) * (100.0 + p.landing_allowance_s) * (1.0 + p.margin), 2e-4);
  p.margin = -1.0;
  EXPECT_THROW(EnergyReserve(p, FromNorth(0.0), physics::ThesisAirframe(), 10.0, 5.0, 3.0),
               std::invalid_argument);
}

TEST(EnergyReserve, AnEmptierPackDrawsMoreChargeForTheSamePower) {
  EnergyReserve e({}, FromNorth(0.0), physics::ThesisAirframe(), 10.0, 5.0, 3.0);
  for (int k = 0; k <= 600; ++k) e.Observe(k, 0.9 - 0.0005 * k, true);
  // The cell's voltage falls from 3.64 V at half charge to 3.42 V at 20 %: the drain rises.
  const double ratio = physics::CellVoltage(0.5) / physics::CellVoltage(0.8);
  EXPECT_NEAR(e.drain_per_s(0.2) / e.drain_per_s(0.5), ratio, 1e-9);
  EXPECT_GT(ratio, 1.05);
  // The same flight costs more charge from a lower start, and more than the drain at the start
  // says: the voltage falls on the way.
  const double from_half = e.SocFor(400.0, 0.5) - EnergyParams{}.floor_soc;
  const double from_low = e.SocFor(400.0, 0.45) - EnergyParams{}.floor_soc;
  EXPECT_GT(from_low, from_half);
  EXPECT_GT(from_half, e.drain_per_s(0.5) * (400.0 + 30.0) * 1.2);
}

TEST(EnergyReserve, InTurbulenceTheTopAirspeedIsTakenOneGustLower) {
  const physics::Airframe thesis = physics::ThesisAirframe();
  physics::WindParams gusty = FromNorth(6.0);
  gusty.turbulence = true;
  const EnergyReserve steady({}, FromNorth(6.0), thesis, 10.0, 5.0, 3.0);
  const EnergyReserve turbulent({}, gusty, thesis, 10.0, 5.0, 3.0);
  const double w = physics::WindModel(gusty, 0).MeanAt(100.0).norm();
  const double top = physics::MaxLevelAirspeed(thesis) - physics::DrydenAt(100.0, 6.0).sigma_u_m_s;
  const std::vector<Eigen::Vector3d> north = {{0, 0, 100}, {0, 1000, 100}};
  const double mean = Power(std::sqrt(100.0 + w * w));
  EXPECT_NEAR(turbulent.FlightTimeS(north, 0.0), 1000.0 / (top - w) * Power(top) / mean, 1e-6);
  EXPECT_GT(turbulent.FlightTimeS(north, 0.0), steady.FlightTimeS(north, 0.0));
}

}  // namespace
}  // namespace swarm::brain
