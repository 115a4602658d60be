// Sensor model, coverage and probability maps, partitions, rescue collections.
#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "swarm/planning/coverage.hpp"
#include "swarm/planning/partition.hpp"
#include "swarm/planning/patterns.hpp"
#include "swarm/planning/rescue.hpp"
#include "swarm/planning/sensor.hpp"

namespace swarm::planning {
namespace {

TEST(SensorTest, Table51RatesAndInterpolation) {
  const DetectionRates at100 = RatesAtHeight(100);
  EXPECT_DOUBLE_EQ(at100.alpha, 0.028369);
  EXPECT_DOUBLE_EQ(at100.beta, 0.0);
  EXPECT_FALSE(at100.clamped);
  const DetectionRates at125 = RatesAtHeight(125);
  EXPECT_NEAR(at125.alpha, 0.5 * (0.028369 + 0.026099), 1e-12);
  EXPECT_NEAR(at125.beta, 0.5 * 0.046211, 1e-12);
  const DetectionRates low = RatesAtHeight(20), high = RatesAtHeight(400);
  EXPECT_TRUE(low.clamped);
  EXPECT_TRUE(high.clamped);
  EXPECT_DOUBLE_EQ(low.alpha, 0.243599);
  EXPECT_DOUBLE_EQ(high.beta, 0.046745);
  EXPECT_FALSE(RatesAtHeight(200).clamped);
}

TEST(SensorTest, NadirFootprintOnFlatGround) {
  const CameraParams cam;
  const Polygon fp =
      Footprint(cam, {100, 200, 100}, Eigen::Quaterniond::Identity(), physics::Terrain());
  const double side = cam.SweepWidth(100);
  EXPECT_NEAR(side, 2 * 100 * std::tan(M_PI / 6), 1e-12);
  EXPECT_NEAR(Area(fp), side * side, 1e-3);
  EXPECT_TRUE(Contains(fp, {100, 200}));
  // Over a hill the ground is nearer: a smaller footprint.
  const physics::Terrain hill({{Eigen::Vector2d(100, 200), 50, 200, 200}});
  EXPECT_LT(Area(Footprint(cam, {100, 200, 100}, Eigen::Quaterniond::Identity(), hill)),
            0.5 * side * side);
  // Rolled 20 degrees about +x (right side down): the camera looks left, to +y.
  const Polygon tilted = Footprint(
      cam, {100, 200, 100}, Eigen::Quaterniond(Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX())),
      physics::Terrain());
  const auto [lo, hi] = Bounds(tilted);
  EXPECT_GT(0.5 * (lo.y() + hi.y()), 200 + 10);
}

TEST(SensorTest, BayesClosedForms) {
  for (double p : {0.01, 0.3, 0.5, 0.9}) {
    for (double a : {0.0011, 0.028369, 0.243599}) {
      for (double b : {0.0, 0.046211, 0.3}) {
        EXPECT_NEAR(PosteriorAfterDetection(p, a, b), (1 - b) * p / ((1 - b) * p + a * (1 - p)),
                    1e-12);
        EXPECT_NEAR(PosteriorAfterNoDetection(p, a, b), b * p / (b * p + (1 - a) * (1 - p)), 1e-12);
      }
    }
  }
  // Confirmation: at 50 m (many false alarms) one detection of a 10 % prior leaves doubt and
  // three make it likely; at 100 m one is already convincing.
  const DetectionRates r = RatesAtHeight(50);
  double p = PosteriorAfterDetection(0.1, r.alpha, r.beta);
  EXPECT_LT(p, 0.4);
  p = PosteriorAfterDetection(PosteriorAfterDetection(p, r.alpha, r.beta), r.alpha, r.beta);
  EXPECT_GT(p, 0.85);
  const DetectionRates r100 = RatesAtHeight(100);
  EXPECT_GT(PosteriorAfterDetection(0.1, r100.alpha, r100.beta), 0.75);
}

TEST(SensorTest, DrawsMatchTheRates) {
  const Polygon fp = Rectangle({0, 0}, {100, 100});
  DetectionRates r;
  r.alpha = 0.2;
  r.beta = 0.1;
  std::mt19937_64 rng(5);
  int hits = 0, alarms = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    for (const auto& o : Look(fp, {{50, 50}, {500, 500}}, r, 1.0, &rng)) {
      if (o.true_survivor) {
        ++hits;
        EXPECT_EQ(o.survivor_index, 0);  // the one outside is never seen
      } else {
        ++alarms;
        EXPECT_TRUE(Contains(fp, o.p_W));
      }
    }
  }
  EXPECT_NEAR(hits / double(n), 0.9, 0.01);
  EXPECT_NEAR(alarms / double(n), 0.2, 0.01);
}

TEST(CoverageTest, ClosedFormPods) {
  EXPECT_NEAR(RandomSearchPod(1.0), 0.632, 5e-4);
  EXPECT_NEAR(InverseCubePod(1.0), 0.790, 5e-4);
  EXPECT_NEAR(InverseCubePod(2.0), 0.988, 5e-4);
  EXPECT_NEAR(CumulativePod({0.5, 0.5, 0.2}), 1 - 0.5 * 0.5 * 0.8, 1e-12);
}

TEST(CoverageTest, LooksAccumulatePod) {
  CoverageGrid g(Rectangle({0, 0}, {100, 100}), 10, 0.5);  // seen at a POD of one half
  EXPECT_EQ(g.CellCount(), 100);
  g.RecordLook(Rectangle({0, 0}, {50, 100}), 0.6);
  EXPECT_NEAR(g.CoveredFraction(), 0.5, 1e-12);
  g.RecordLook(Rectangle({0, 0}, {50, 100}), 0.5);
  EXPECT_NEAR(g.CumulativePod(g.CellAt({5, 5})), 1 - 0.4 * 0.5, 1e-12);
  EXPECT_EQ(g.CumulativePod(g.CellAt({95, 5})), 0.0);
  EXPECT_EQ(g.UncoveredCells().size(), 50u);
}

TEST(CoverageTest, APlaceCountsAsSweptOnceItsLooksTogetherReachTheSweptPod) {
  CoverageGrid g(Rectangle({0, 0}, {100, 100}), 10);
  ASSERT_DOUBLE_EQ(kSweptPod, 0.99);
  // One look at 0.95 leaves a survivor there a 5 % chance of a miss: not swept.
  g.RecordLook(Rectangle({0, 0}, {50, 100}), 0.95);
  EXPECT_EQ(g.CoveredFraction(), 0.0);
  // A second brings the miss to 0.25 %.
  g.RecordLook(Rectangle({0, 0}, {50, 100}), 0.95);
  EXPECT_NEAR(g.CoveredFraction(), 0.5, 1e-12);
  // The corner a footprint ending at x = 50 shares with the next column was seen twice too,
  // but the next column's centres never: it is not swept.
  EXPECT_FALSE(g.Swept(g.CellAt({55, 5})));
}

TEST(CoverageTest, APlaceNeedingSeveralSightingsCountsOnceThatManyDetectionsAreLikely) {
  const Polygon area = Rectangle({0, 0}, {100, 100});
  const Polygon half = Rectangle({0, 0}, {50, 100});
  // Given a grid whose searcher reports after 3 sightings: with certain looks, 3 looks.
  CoverageGrid sure(area, 10, kSweptPod, 3);
  sure.RecordLook(half, 1.0);
  sure.RecordLook(half, 1.0);
  EXPECT_EQ(sure.CoveredFraction(), 0.0);
  sure.RecordLook(half, 1.0);
  EXPECT_NEAR(sure.CoveredFraction(), 0.5, 1e-12);
  // With looks of POD 0.5: P(fewer than 3 of n) is 1.9 % at n = 12, 1.1 % at 13, 0.65 % at 14.
  CoverageGrid coin(area, 10, kSweptPod, 3);
  for (int n = 1; n <= 13; ++n) coin.RecordLook(half, 0.5);
  EXPECT_EQ(coin.CoveredFraction(), 0.0);
  coin.RecordLook(half, 0.5);
  EXPECT_NEAR(coin.CoveredFraction(), 0.5, 1e-12);
  // One sighting is the grid of before: one certain look.
  CoverageGrid one(area, 10, kSweptPod, 1);
  one.RecordLook(half, 1.0);
  EXPECT_NEAR(one.CoveredFraction(), 0.5, 1e-12);
  EXPECT_THROW(CoverageGrid(area, 10, kSweptPod, 0), std::invalid_argument);
}

// The covered fraction is kept as cells are swept and merged: it always equals a count of the
// swept area cells, on a triangle whose bounding box has cells outside the area.
TEST(CoverageTest, TheKeptFractionEqualsACountAfterLooksAndMerges) {
  const Polygon area = {{0, 0}, {300, 0}, {0, 300}};
  CoverageGrid a(area, 5), b(area, 5);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-20, 300);
  auto counted = [](const CoverageGrid& g) {
    std::size_t n = 0;
    for (int i : g.AreaCells()) n += g.Swept(i) ? 1 : 0;
    return static_cast<double>(n) / static_cast<double>(g.AreaCells().size());
  };
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector2d c(u(rng), u(rng));
    (k % 2 ? a : b).RecordLook(Rectangle(c, c + Eigen::Vector2d(30, 25)), 0.995);
    if (k % 7 == 0) {
      ASSERT_TRUE(a.Merge(b.bits()));
    }
    ASSERT_EQ(a.CoveredFraction(), counted(a)) << k;
    ASSERT_EQ(b.CoveredFraction(), counted(b)) << k;
  }
  ASSERT_TRUE(b.Merge(a.bits()));
  ASSERT_TRUE(b.Merge(a.bits()));  // twice: nothing counted twice
  EXPECT_EQ(b.CoveredFraction(), counted(b));
  EXPECT_GT(b.CoveredFraction(), 0.0);
}

TEST(CoverageTest, MergeIsOrderIndependentAndIdempotent) {
  const Polygon area = Rectangle({0, 0}, {300, 300});
  std::vector<CoverageGrid> agents(3, CoverageGrid(area, 5));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 280);
  for (auto& g : agents) {
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector2d c(u(rng), u(rng));
      g.RecordLook(Rectangle(c, c + Eigen::Vector2d(20, 20)), 1.0);
    }
  }
  std::vector<int> order = {0, 1, 2};
  std::vector<std::uint8_t> first;
  do {
    CoverageGrid m(area, 5);
    for (int i : order) ASSERT_TRUE(m.Merge(agents[i].bits()));
    for (int i : order) ASSERT_TRUE(m.Merge(agents[i].bits()));  // duplicates change nothing
    if (first.empty()) first = m.bits();
    EXPECT_EQ(m.bits(), first);
  } while (std::next_permutation(order.begin(), order.end()));
  CoverageGrid other(Rectangle({0, 0}, {100, 100}), 5);
  EXPECT_FALSE(other.Merge(first));  // another grid: refused
}

TEST(CoverageTest, LookWindowsMergedElsewhereRebuildTheGrid) {
  // An agent publishes only the bytes its own looks swept since its last sample; a grid that
  // merges every window holds what the agent's own grid holds.
  const Polygon area = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};
  CoverageGrid own(area, 5), other(area, 5);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-30, 400);
  std::size_t total_window_bytes = 0;
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector2d c(u(rng), u(rng));
    const int fresh = own.RecordLook(Rectangle(c, c + Eigen::Vector2d(25, 25)), 1.0);
    const auto [first, end] = own.TakeLookWindow();
    ASSERT_EQ(fresh > 0, end > first) << k;
    if (end == first) continue;
    const std::vector<std::uint8_t> window(own.bits().begin() + static_cast<long>(first),
                                           own.bits().begin() + static_cast<long>(end));
    total_window_bytes += window.size();
    std::size_t gained = 0;
    ASSERT_TRUE(other.MergeWindow(first, window, &gained));
    ASSERT_EQ(static_cast<int>(gained), fresh) << k;
    ASSERT_EQ(other.bits(), own.bits()) << k;
    ASSERT_EQ(other.CoveredFraction(), own.CoveredFraction());
  }
  EXPECT_EQ(own.TakeLookWindow().first, own.TakeLookWindow().second) << "taken: empty";
  EXPECT_LT(total_window_bytes, 40 * own.bits().size() / 4) << "windows are not snapshots";
  // Windows that run past the bitset change nothing.
  const auto before = other.bits();
  EXPECT_FALSE(other.MergeWindow(other.bits().size(), {0xFF}));
  EXPECT_FALSE(other.MergeWindow(1, std::vector<std::uint8_t>(other.bits().size(), 0xFF)));
  EXPECT_EQ(other.bits(), before);
}

TEST(CoverageTest, UncoveredCellsInAPolygonAreTheUncoveredCellsItContains) {
  const Polygon area = {{0, 0}, {300, 0}, {0, 300}};
  CoverageGrid g(area, 10);
  g.RecordLook(Rectangle({0, 0}, {120, 90}), 1.0);
  const std::vector<Polygon> regions = {Rectangle({50, 50}, {250, 130}),
                                        {{-50, -50}, {200, 20}, {40, 400}},  // past the grid
                                        Rectangle({0, 0}, {100, 80})};       // all swept
  for (const auto& r : regions) {
    std::vector<int> expected;
    for (int c : g.UncoveredCells()) {
      if (Contains(r, g.CellCenter(c))) expected.push_back(c);
    }
    EXPECT_EQ(g.UncoveredCellsIn(r), expected);
  }
  EXPECT_TRUE(g.UncoveredCellsIn(regions[2]).empty());
  EXPECT_FALSE(g.UncoveredCellsIn(regions[0]).empty());
}

TEST(CoverageTest, ProbabilityMapBayes) {
  CoverageGrid g(Rectangle({0, 0}, {100, 100}), 10);
  ProbabilityMap m(g);
  EXPECT_NEAR(m.Total(), 1.0, 1e-12);
  std::vector<int> looked;
  for (int i = 0; i < 30; ++i) looked.push_back(i);
  const double pod = 0.8, before = m.Poc(0), other_before = m.Poc(50);
  m.UnsuccessfulLook(looked, pod);
  const double den = 1.0 - 0.3 * pod;
  EXPECT_NEAR(m.Poc(0), before * (1 - pod) / den, 1e-12);
  EXPECT_NEAR(m.Poc(50), other_before / den, 1e-12);
  EXPECT_NEAR(m.Total(), 1.0, 1e-12);
  EXPECT_NEAR(m.ProbabilityOfSuccess(), 0.3 * pod, 1e-12);
  // A datum prior is peaked at the datum.
  ProbabilityMap d(g, {55, 55}, 15);
  EXPECT_GT(d.Poc(g.CellAt({55, 55})), d.Poc(g.CellAt({5, 5})));
  EXPECT_NEAR(d.Total(), 1.0, 1e-12);
}

TEST(CoverageTest, LooksWithFalseAlarmsAndMisses) {
  CoverageGrid g(Rectangle({0, 0}, {100, 100}), 10);
  ProbabilityMap m(g);
  const std::vector<int> looked = {0, 1, 2, 3, 4};  // 5 % of the mass
  const double a = 0.03, b = 0.05;
  m.Look(looked, true, a, b);
  // Closed form: looked cells (1 - b) p, others a p, normalised.
  const double p = 0.01, z = 5 * (1 - b) * p + 95 * a * p;
  EXPECT_NEAR(m.Poc(0), (1 - b) * p / z, 1e-12);
  EXPECT_NEAR(m.Poc(50), a * p / z, 1e-12);
  EXPECT_NEAR(m.Total(), 1.0, 1e-12);
  ProbabilityMap n(g);
  n.Look(looked, false, a, b);
  const double z2 = 5 * b * p + 95 * (1 - a) * p;
  EXPECT_NEAR(n.Poc(0), b * p / z2, 1e-12);
  EXPECT_NEAR(n.Poc(50), (1 - a) * p / z2, 1e-12);
  // With a = 0 and b = 1 - pod a miss is the unsuccessful look above.
  ProbabilityMap u(g), v(g);
  u.Look(looked, false, 0.0, 1.0 - 0.8);
  v.UnsuccessfulLook(looked, 0.8);
  EXPECT_NEAR(u.Poc(0), v.Poc(0), 1e-12);
  EXPECT_NEAR(u.Poc(50), v.Poc(50), 1e-12);
}

TEST(GeometryTest, DatumCircle) {
  EXPECT_DOUBLE_EQ(DatumRadius(1e6), 500.0);  // eq. 5.1
  const Polygon d = DatumArea({100, 200}, 1e6);
  EXPECT_NEAR(Area(d), M_PI * 500 * 500, 0.002 * M_PI * 500 * 500);  // 64-gon
  EXPECT_TRUE(Contains(d, {100, 200}));
  EXPECT_FALSE(Contains(d, {100, 710}));
}

// Every area cell lies in exactly one strip.
void ExpectExactPartition(const Polygon& area, const std::vector<Strip>& strips) {
  CoverageGrid g(area, 5);
  for (int i : g.AreaCells()) {
    int n = 0;
    for (const auto& s : strips) n += Contains(s.area_W, g.CellCenter(i)) ? 1 : 0;
    // A centre on a shared edge counts for both: cells are 5 m, strips never split one here.
    EXPECT_EQ(n, 1) << g.CellCenter(i).transpose();
  }
  double a = 0;
  for (const auto& s : strips) a += Area(s.area_W);
  EXPECT_NEAR(a, Area(area), 1e-6);
}

TEST(PartitionTest, EqualAndTransitAwareStrips) {
  // A long area (legs of 500 m, transits up to 2 km): where transit matters.
  const Polygon area = Rectangle({0, 0}, {2000, 500});
  // All five start from a base at the south-west corner: far strips cost a long transit.
  const std::vector<Eigen::Vector2d> starts(5, Eigen::Vector2d(0, 0));
  const auto equal = EqualStrips(area, 5, 50, starts, 10);
  const auto aware = TransitAwareStrips(area, starts, 50, 10);
  ExpectExactPartition(area, equal);
  ExpectExactPartition(area, aware);
  double eq_max = 0, aw_max = 0, aw_min = 1e9;
  for (const auto& s : equal) eq_max = std::max(eq_max, s.time_s);
  for (const auto& s : aware) {
    aw_max = std::max(aw_max, s.time_s);
    aw_min = std::min(aw_min, s.time_s);
  }
  EXPECT_LT(aw_max, 0.95 * eq_max);             // the makespan improves
  EXPECT_LT((aw_max - aw_min) / aw_max, 0.15);  // and everyone finishes near together
  std::cout << "[ figure ] 5 agents from a corner: equal strips " << eq_max << " s, transit-aware "
            << aw_max << " s\n";
}

TEST(PartitionTest, AStripSearchedFromOneEndIsCutAlongItsLength) {
  // Four from the west end of a 3000 x 300 m strip, S = 75 m: blocks one after another would
  // leave the last one 2.25 km to fly before its first leg; a strip 3 km long each does not.
  const Polygon area = Rectangle({0, 0}, {3000, 300});
  const std::vector<Eigen::Vector2d> starts = {{10, 120}, {10, 140}, {10, 160}, {10, 180}};
  const auto strips = TransitAwareStrips(area, starts, 75, 10);
  ExpectExactPartition(area, strips);
  double makespan = 0;
  for (const auto& s : strips) {
    const auto [lo, hi] = Bounds(s.area_W);
    EXPECT_NEAR(hi.x() - lo.x(), 3000.0, 1e-9) << "the whole length";
    EXPECT_NEAR(hi.y() - lo.y(), 75.0, 1e-9);
    makespan = std::max(makespan, s.time_s);
  }
  EXPECT_LT(makespan, 3000.0 / 10 + 20.0) << "one leg each, and the way to it";
}

TEST(PartitionTest, MoreAgentsThanLegsEachGetALegInsideTheArea) {
  // 17 agents, but only 15 legs of 100 m across 1500 m: narrower legs, every agent flies one.
  const Polygon area = Rectangle({0, 0}, {1500, 1000});
  std::vector<Eigen::Vector2d> starts;
  for (int k = 0; k < 17; ++k) starts.emplace_back(400 + 30 * k, 50);
  const auto strips = TransitAwareStrips(area, starts, 100, 10);
  ExpectExactPartition(area, strips);
  double makespan = 0;
  for (const auto& s : strips) {
    EXPECT_GT(Area(s.area_W), 0.5 * 1500 * 1000 / 17) << "an agent left idle";
    for (const auto& v : s.area_W) EXPECT_LE(v.x(), 1500 + 1e-9) << "a strip past the area";
    makespan = std::max(makespan, s.time_s);
  }
  // One leg of 1000 m each, plus the farthest transit (about 1100 m at 10 m/s).
  EXPECT_LT(makespan, 230.0);
}

TEST(PartitionTest, LowerBoundExamples) {
  for (auto [n, t] :
       std::vector<std::pair<int, double>>{{1, 1000}, {2, 500}, {5, 200}, {10, 100}}) {
    EXPECT_NEAR(SearchTimeLowerBound(1e6, n, 100, 10, 0), t, 1e-9);
  }
  EXPECT_NEAR(SearchTimeLowerBound(1e6, 10, 100, 10, 1500), 150, 1e-9);
}

TEST(PartitionTest, RepartitionAssignsEveryCellOnceByHealth) {
  const Polygon area = Rectangle({0, 0}, {500, 500});
  CoverageGrid g(area, 10);
  g.RecordLook(Rectangle({0, 0}, {200, 500}), 1.0);  // the left part is done
  const std::vector<int> left = g.UncoveredCells();
  const std::vector<Eigen::Vector2d> agents = {{250, 0}, {450, 0}, {300, 500}};
  const std::vector<double> health = {1.0, 0.5, 0.0};  // the third is unfit
  const auto parts = RepartitionCells(g, left, agents, health);
  std::multiset<int> all;
  for (const auto& p : parts) all.insert(p.begin(), p.end());
  EXPECT_EQ(all.size(), left.size());
  EXPECT_EQ(std::set<int>(all.begin(), all.end()).size(), left.size());  // never twice
  EXPECT_TRUE(parts[2].empty());
  EXPECT_NEAR(double(parts[0].size()) / double(left.size()), 2.0 / 3.0, 0.01);
}

TEST(RescueTest, CollectionsRespectTheRadiusAndTakeEveryone) {
  const std::vector<Eigen::Vector2d> s = {{120, 180}, {170, 230}, {420, 860}, {470, 900},
                                          {820, 780}, {610, 520}, {880, 150}, {920, 210},
                                          {250, 560}, {660, 640}};
  const auto cols = ClusterSurvivors(s, 100);
  std::multiset<int> seen;
  for (const auto& c : cols) {
    EXPECT_LE(c.radius_m, 100 + 1e-9);
    for (int m : c.members) {
      seen.insert(m);
      EXPECT_LE((s[m] - c.center_W).norm(), 100 + 1e-6);
    }
  }
  EXPECT_EQ(seen.size(), s.size());
  EXPECT_EQ(std::set<int>(seen.begin(), seen.end()).size(), s.size());
  // Survivors 40-70 m apart share collections: far fewer collections than survivors.
  EXPECT_LE(cols.size(), 7u);
  std::cout << "[ figure ] case-study survivors: " << cols.size() << " collections\n";
}

TEST(RescueTest, SmallestEnclosingCircleKnownAnswers) {
  const Collection a = SmallestEnclosingCircle({{0, 0}, {2, 0}, {1, 0.1}});
  EXPECT_TRUE(a.center_W.isApprox(Eigen::Vector2d(1, 0), 1e-12));
  EXPECT_NEAR(a.radius_m, 1.0, 1e-12);
  const Collection b = SmallestEnclosingCircle({{0, 0}, {2, 0}, {1, std::sqrt(3.0)}});
  EXPECT_NEAR(b.radius_m, 2.0 / std::sqrt(3.0), 1e-12);
}

TEST(RescueTest, AssignmentAndFlightLevel) {
  std::vector<Collection> cols(2);
  cols[0].center_W = {900, 900};
  cols[0].members = {0, 1, 2};
  cols[1].center_W = {100, 100};
  cols[1].members = {3};
  const auto who = AssignRescuers(cols, {{110, 90}, {880, 910}});
  EXPECT_EQ(who[0], 1);
  EXPECT_EQ(who[1], 0);
  const physics::Terrain t({{Eigen::Vector2d(500, 500), 100, 120, 120}});
  EXPECT_TRUE(FlightLevelClears(t, {0, 0}, {1000, 1000}, 120, 10));  // over the summit
  EXPECT_FALSE(FlightLevelClears(t, {0, 0}, {1000, 1000}, 90, 10));
}

}  // namespace
}  // namespace swarm::planning

namespace swarm::planning {
namespace {

TEST(GeometryTest, VoronoiCellsTileTheAreaAndHoldTheirNearestPoints) {
  const Polygon area = Rectangle({0, 0}, {1000, 1000});
  const std::vector<Eigen::Vector2d> sites = {
      {250, 250}, {750, 750}, {750, 250}, {250, 750}, {500, 500}};
  const auto cells = VoronoiCells(area, sites);
  ASSERT_EQ(cells.size(), sites.size());
  double total = 0.0;
  for (const auto& c : cells) total += Area(c);
  EXPECT_NEAR(total, 1e6, 1e-6);
  EXPECT_NEAR(Area(cells[4]), 125000.0, 1e-6);  // the centre's diamond
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d p(u(rng), u(rng));
    size_t nearest = 0;
    for (size_t k = 1; k < sites.size(); ++k) {
      if ((p - sites[k]).norm() < (p - sites[nearest]).norm()) nearest = k;
    }
    EXPECT_TRUE(Contains(cells[nearest], p)) << p.transpose();
  }
  // Half-plane clipping keeps the side the normal points to.
  const Polygon left = ClipToHalfPlane(area, {400, 0}, {-1, 0});
  EXPECT_NEAR(Area(left), 400000.0, 1e-6);
}

}  // namespace
}  // namespace swarm::planning
