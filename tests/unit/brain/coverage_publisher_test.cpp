// The coverage publisher: one sample a period at most, windows of own sweeps, snapshots when
// due, nothing for an empty map or a quiet agent.
#include <gtest/gtest.h>

#include <stdexcept>

#include "swarm/brain/coverage_publisher.hpp"
#include "swarm/planning/geometry.hpp"

namespace swarm::brain {
namespace {

constexpr double kPeriod = 0.2;

struct Fixture {
  planning::CoverageGrid grid{planning::Rectangle({0, 0}, {400, 400}), 10.0};
  CoveragePublisher publisher{4, kPeriod};
  // A look that cannot miss over [lo, hi]; tells the publisher when it swept anything new.
  void Sweep(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    if (grid.RecordLook(planning::Rectangle(lo, hi), 1.0) > 0) publisher.Swept();
  }
  std::vector<types::CoverageState> Sample(double p) {
    Outbox out;
    publisher.Sample(&grid, p, p, &out);
    return out.coverage;
  }
};

TEST(CoveragePublisher, NothingSweptNothingSaid) {
  Fixture f;
  EXPECT_TRUE(f.Sample(1.0).empty());
  f.publisher.SnapshotDue();
  EXPECT_TRUE(f.Sample(2.0).empty()) << "an empty map is never said";
}

TEST(CoveragePublisher, OwnSweepsGoAsAWindowAtMostOnceAPeriod) {
  Fixture f;
  f.Sweep({0, 200}, {400, 220});
  const auto first = f.Sample(1.0);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].agent_id, 4u);
  EXPECT_EQ(first[0].seq, 1u);
  EXPECT_GT(first[0].first_byte, 0u) << "a window starts where the new sweeps do";
  EXPECT_LT(first[0].swept_bits.size(), f.grid.bits().size());
  f.Sweep({0, 300}, {400, 320});
  EXPECT_TRUE(f.Sample(1.0 + 0.5 * kPeriod).empty()) << "within the period";
  const auto second = f.Sample(1.0 + kPeriod);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].seq, 2u);
  EXPECT_TRUE(f.Sample(2.0).empty()) << "nothing new";
}

TEST(CoveragePublisher, ASnapshotCarriesTheWholeMap) {
  Fixture f;
  f.Sweep({0, 0}, {400, 20});
  f.Sample(1.0);
  f.publisher.SnapshotDue();
  const auto snap = f.Sample(2.0);
  ASSERT_EQ(snap.size(), 1u);
  EXPECT_EQ(snap[0].first_byte, 0u);
  EXPECT_EQ(snap[0].swept_bits, f.grid.bits());
}

TEST(CoveragePublisher, HurryLetsTheNextSampleGoAtOnceAndQuietForgetsWhatWasDue) {
  Fixture f;
  f.Sweep({0, 0}, {400, 20});
  ASSERT_EQ(f.Sample(1.0).size(), 1u);
  f.Sweep({0, 100}, {400, 120});
  f.publisher.Hurry();
  EXPECT_EQ(f.Sample(1.0 + 0.1 * kPeriod).size(), 1u);
  f.Sweep({0, 200}, {400, 220});
  f.publisher.Quiet();
  EXPECT_TRUE(f.Sample(5.0).empty());
}

TEST(CoveragePublisher, APeriodMustBePositive) {
  EXPECT_THROW(CoveragePublisher(1, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::brain
