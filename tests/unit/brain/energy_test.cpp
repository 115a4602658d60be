// The energy to get home: flight time against the forecast wind, the charge it takes, and the
// drain learnt from the battery's readings.
#include "swarm/brain/energy.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace swarm::brain {
namespace {

physics::WindParams FromNorth(double w20) {
  physics::WindParams w;
  w.speed_20ft_m_s = w20;
  w.from_direction_deg = 0.0;  // blows towards the south (-y)
  return w;
}

TEST(EnergyReserve, AFlightIntoTheWindCostsMoreThanDownwind) {
  const EnergyReserve calm({}, FromNorth(0.0), 10.0, 5.0, 3.0, 30.0);
  // 1 km north at 100 m, then 50 m down: 100 s + 50 / 3 s.
  const std::vector<Eigen::Vector3d> north = {{0, 0, 100}, {0, 1000, 100}, {0, 1000, 50}};
  EXPECT_NEAR(calm.FlightTimeS(north, 0.0), 100.0 + 50.0 / 3.0, 1e-9);
  const EnergyReserve windy({}, FromNorth(4.0), 10.0, 5.0, 3.0, 30.0);
  const double w = physics::WindModel(FromNorth(4.0), 0).MeanAt(100.0).norm();
  const std::vector<Eigen::Vector3d> up = {{0, 0, 100}, {0, 1000, 100}};
  const std::vector<Eigen::Vector3d> down = {{0, 1000, 100}, {0, 0, 100}};
  // Into the wind the airspeed is v + w, downwind v - w; the mean square is v^2 + w^2.
  const double mean2 = 100.0 + w * w;
  EXPECT_NEAR(windy.FlightTimeS(up, 0.0), 100.0 * (0.5 + 0.5 * (10 + w) * (10 + w) / mean2), 1e-6);
  EXPECT_NEAR(windy.FlightTimeS(down, 0.0), 100.0 * (0.5 + 0.5 * (10 - w) * (10 - w) / mean2),
              1e-6);
  EXPECT_GT(windy.FlightTimeS(up, 0.0), calm.FlightTimeS(up, 0.0));
  EXPECT_LT(windy.FlightTimeS(down, 0.0), calm.FlightTimeS(down, 0.0));
  EXPECT_TRUE(std::isinf(windy.SocFor(std::numeric_limits<double>::infinity())));
}

TEST(EnergyReserve, IntoAWindNearTheTopAirspeedTheGroundSpeedIsWhatIsLeft) {
  // The mean wind at 100 m from W20 = 6: about 10.6 m/s from the north.
  const double w = physics::WindModel(FromNorth(6.0), 0).MeanAt(100.0).norm();
  ASSERT_GT(w, 10.0);
  const double top = 16.0;
  const EnergyReserve e({}, FromNorth(6.0), 10.0, 5.0, 3.0, top);
  const std::vector<Eigen::Vector3d> north = {{0, 0, 100}, {0, 1000, 100}};
  const std::vector<Eigen::Vector3d> south = {{0, 1000, 100}, {0, 0, 100}};
  // Northward the ground speed is top - w (not the cruise 10 m/s), at airspeed top.
  const double g = top - w;
  const double mean2 = 100.0 + w * w;
  EXPECT_NEAR(e.FlightTimeS(north, 0.0), 1000.0 / g * (0.5 + 0.5 * top * top / mean2), 1e-6);
  // Downwind the cruise holds.
  EXPECT_NEAR(e.FlightTimeS(south, 0.0), 100.0 * (0.5 + 0.5 * (10 - w) * (10 - w) / mean2), 1e-6);
  // Across the wind at top airspeed the vehicle holds its track only while w < top.
  const std::vector<Eigen::Vector3d> east = {{0, 0, 100}, {1000, 0, 100}};
  ASSERT_GT(std::sqrt(top * top - w * w), 10.0);  // room for the cruise speed across it
  EXPECT_NEAR(e.FlightTimeS(east, 0.0), 100.0 * (0.5 + 0.5 * (100.0 + w * w) / mean2), 1e-6);
  // A wind stronger than the top airspeed: home cannot be reached into it.
  const EnergyReserve slow({}, FromNorth(6.0), 10.0, 5.0, 3.0, 0.9 * w);
  EXPECT_TRUE(std::isinf(slow.FlightTimeS(north, 0.0)));
  EXPECT_TRUE(std::isinf(slow.FlightTimeS(east, 0.0)));
  EXPECT_TRUE(std::isfinite(slow.FlightTimeS(south, 0.0)));
}

TEST(EnergyReserve, TheDrainIsLearntInFlightAndTheChargeCoversMarginAndFloor) {
  EnergyParams p;
  EnergyReserve e(p, FromNorth(0.0), 10.0, 5.0, 3.0, 30.0);
  EXPECT_DOUBLE_EQ(e.drain_per_s(), p.initial_drain_per_s);
  // Ten minutes at 0.05 % a second.
  for (int k = 0; k <= 600; ++k) e.Observe(k, 1.0 - 0.0005 * k, true);
  EXPECT_NEAR(e.drain_per_s(), 0.0005, 2e-5);
  // On the ground nothing is learnt.
  for (int k = 601; k <= 700; ++k) e.Observe(k, 0.7, false);
  EXPECT_NEAR(e.drain_per_s(), 0.0005, 2e-5);
  EXPECT_NEAR(e.SocFor(100.0),
              e.drain_per_s() * (100.0 + p.landing_allowance_s) * (1.0 + p.margin) + p.floor_soc,
              1e-12);
  p.margin = -1.0;
  EXPECT_THROW(EnergyReserve(p, FromNorth(0.0), 10.0, 5.0, 3.0, 30.0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::brain
