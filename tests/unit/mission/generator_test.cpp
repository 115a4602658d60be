// The mission fuzzer's scenario generator: every scenario it makes is valid, the same seed
// makes the same scenario, and the seeds span what the fuzzer promises (concave areas, bases
// outside, every strategy, survivors on edges and corners, wind with turbulence, terrain).
#include "swarm/mission/generator.hpp"

#include <map>
#include <set>

#include <gtest/gtest.h>

#include "swarm/mission/scenario.hpp"
#include "swarm/physics/airframe.hpp"
#include "swarm/planning/geometry.hpp"
#include "swarm/planning/sensor.hpp"

namespace swarm::mission {
namespace {

bool Convex(const std::vector<Eigen::Vector2d>& p) {
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d a = p[(i + 1) % p.size()] - p[i],
                          b = p[(i + 2) % p.size()] - p[(i + 1) % p.size()];
    if (a.x() * b.y() - a.y() * b.x() < -1e-9) return false;  // counter-clockwise after loading
  }
  return true;
}

double EdgeDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  double best = 1e300;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d ab = poly[i] - poly[j];
    const double u = std::clamp((q - poly[j]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (poly[j] + u * ab - q).norm());
  }
  return best;
}

TEST(ScenarioGenerator, EveryScenarioIsValidAndTheSeedsSpanTheSpace) {
  std::set<std::string> strategies;
  int concave = 0, base_outside = 0, on_edge = 0, turbulent = 0, peaks = 0, rescuers = 0, sar = 0,
      large = 0, rescued = 0, swapped = 0, strong = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const std::string yaml = RandomScenarioYaml(seed);
    Scenario s;
    ASSERT_NO_THROW(s = ParseScenario(yaml, "random.yaml")) << yaml;
    EXPECT_EQ(s.name, "random_" + std::to_string(seed));
    EXPECT_GE(s.area_W.size(), 3u);
    EXPECT_LE(s.area_W.size(), 12u);
    const double km2 = planning::Area(s.area_W) / 1e6;
    // Under 0.1 km2 only where the swarm could sweep no more on one battery (one hybrid
    // searcher: 0.08 km2).
    EXPECT_GE(km2, 0.05) << seed;
    large += km2 >= 1.0;
    EXPECT_LE(km2, 3.1) << seed;
    EXPECT_GE(s.agents.size(), 1u);
    EXPECT_LE(s.agents.size(), 25u);
    EXPECT_LE(s.wind.speed_20ft_m_s, 10.0);
    // A crew swaps packs at the base, or the wind is light: the area is sized to one pack.
    swapped += s.battery_swap_s > 0.0;
    if (s.battery_swap_s == 0.0) {
      EXPECT_LE(s.wind.speed_20ft_m_s, 4.0) << seed;
    }
    strong += s.wind.speed_20ft_m_s > 6.0;
    strategies.insert(ToString(s.strategy));
    concave += !Convex(s.area_W);
    base_outside += !PolygonContains(s.area_W, s.base_W);
    turbulent += s.wind.turbulence;
    peaks += !s.terrain.empty();
    int here = 0;
    for (const auto& a : s.agents) here += a.role == types::Role::kRescue;
    rescuers += here;
    // Two collections a battery at most, fewer where the area is far from the base.
    if (here > 0) {
      EXPECT_LE(s.survivors.size(), 2u * static_cast<unsigned>(here)) << seed;
    }
    rescued += here > 0 && !s.survivors.empty();
    for (const auto& v : s.survivors) on_edge += EdgeDistance(s.area_W, v.p_W) < 0.5;
    for (size_t i = 0; i < s.survivors.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        EXPECT_GE((s.survivors[i].p_W - s.survivors[j].p_W).head<2>().norm(), 1.0)
            << "seed " << seed << ": survivors " << i + 1 << " and " << j + 1 << " on one spot";
      }
    }
    // Both airframes, each in a wind it is flown in (the loader above refuses others).
    sar += s.agents.front().airframe == "sar_1_5kg";
  }
  EXPECT_GT(sar, 50);
  EXPECT_EQ(swapped, 240) << "four seeds in five";
  EXPECT_GT(strong, 50) << "winds over 6 m/s";
  EXPECT_GT(large, 30) << "areas of a square kilometre and more";
  EXPECT_EQ(strategies.size(), 4u);
  EXPECT_GT(concave, 50);
  EXPECT_GT(base_outside, 50);
  EXPECT_GT(on_edge, 100) << "survivors on edges and corners";
  EXPECT_GT(turbulent, 50);
  EXPECT_GT(peaks, 50);
  EXPECT_GT(rescuers, 50);
  EXPECT_GT(rescued, 40) << "scenarios with rescuers and survivors to serve";
}

TEST(ScenarioGenerator, AnAreaSearchedOnOnePackIsSweptInItFromWhereTheBaseIs) {
  // Each searcher's share, at cruise over the camera's sweep (less the 5 % overlap), in 70 % of
  // a pack's hover endurance less the way to the farthest vertex and back and the climbs, at
  // the strategy's ratio to that bound and a quarter more (docs/faults.md).
  const std::map<std::string, double> ratio = {{"distributed", 1.25},
                                               {"squadron_centralised", 1.8},
                                               {"squadron_decentralised", 1.8},
                                               {"hybrid", 3.1}};
  int one_pack = 0;
  for (std::uint64_t seed = 5; seed <= 1500; seed += 5) {
    const Scenario s = ParseScenario(RandomScenarioYaml(seed), "random.yaml");
    ASSERT_EQ(s.battery_swap_s, 0.0) << seed;
    ++one_pack;
    physics::Airframe airframe;
    ASSERT_TRUE(physics::AirframeByName(s.agents.front().airframe, &airframe));
    int searchers = 0;
    for (const auto& a : s.agents) searchers += a.role == types::Role::kSearch;
    double far_m = 0.0;
    for (const auto& v : s.area_W) far_m = std::max(far_m, (v - s.base_W).norm());
    const double sweep_s = 0.7 * physics::HoverEnduranceS(airframe) - 2.0 * far_m / 10.0 -
                           2.0 * s.search_height_m / 5.0;
    const double rate_m2_s = 10.0 * 0.95 * planning::CameraParams{}.SweepWidth(s.search_height_m);
    const double fits_m2 =
        searchers * std::max(60.0, sweep_s) * rate_m2_s / (1.25 * ratio.at(ToString(s.strategy)));
    EXPECT_LE(planning::Area(s.area_W), fits_m2 * 1.001) << "seed " << seed;
  }
  EXPECT_EQ(one_pack, 300);
}

TEST(ScenarioGenerator, TheSameSeedMakesTheSameScenario) {
  EXPECT_EQ(RandomScenarioYaml(42), RandomScenarioYaml(42));
  EXPECT_NE(RandomScenarioYaml(42), RandomScenarioYaml(43));
}

TEST(ScenarioGenerator, ParamsAreValidated) {
  GeneratorParams p;
  p.max_vertices = 2;
  EXPECT_THROW(RandomScenarioYaml(1, p), std::invalid_argument);
  std::string why;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_EQ(why, "vertices must satisfy 3 <= min <= max <= 64");
}

}  // namespace
}  // namespace swarm::mission
