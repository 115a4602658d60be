// The state topic's failure detector: deadlines missed and writers lost, from arrival times.
#include "swarm/comms/silence_watch.hpp"

#include <gtest/gtest.h>

namespace swarm::comms {
namespace {

WriterKey Key(std::uint8_t id) {
  WriterKey k{};
  k[15] = id;
  return k;
}

// A 10 Hz writer: deadline 2 periods, lease 3.
constexpr double kDeadline = 0.2, kLease = 0.3;

TEST(SilenceWatch, AWriterOnTimeMissesNothingAndIsNeverLost) {
  SilenceWatch watch(kDeadline, kLease);
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.1 * i;
    watch.Heard(Key(1), t);
    EXPECT_TRUE(watch.Lost(t + 0.05).empty()) << "at " << t;
  }
  EXPECT_EQ(watch.deadlines_missed(), 0u);
  EXPECT_EQ(watch.watched(), 1u);
}

TEST(SilenceWatch, AGapCountsOneMissPerDeadlinePeriodItSpans) {
  SilenceWatch watch(kDeadline, 10.0);
  watch.Heard(Key(1), 0.0);
  watch.Heard(Key(1), 0.19);  // in time
  EXPECT_EQ(watch.deadlines_missed(), 0u);
  watch.Heard(Key(1), 0.45);  // due by 0.39: one miss
  EXPECT_EQ(watch.deadlines_missed(), 1u);
  watch.Heard(Key(1), 1.10);  // due by 0.65, 0.85, 1.05: three
  EXPECT_EQ(watch.deadlines_missed(), 4u);
  // Polling in a gap counts what passed, and the sample that ends it does not count it again.
  EXPECT_TRUE(watch.Lost(1.35).empty());  // due by 1.30
  EXPECT_EQ(watch.deadlines_missed(), 5u);
  watch.Heard(Key(1), 1.40);
  EXPECT_EQ(watch.deadlines_missed(), 5u);
}

TEST(SilenceWatch, ASilentWriterIsLostOnceAtTheLeaseAndWatchedAfreshWhenHeardAgain) {
  SilenceWatch watch(kDeadline, kLease);
  watch.Heard(Key(1), 0.0);
  watch.Heard(Key(2), 0.0);
  watch.Heard(Key(2), 0.15);
  EXPECT_TRUE(watch.Lost(0.29).empty());
  EXPECT_EQ(watch.Lost(0.30), std::vector<WriterKey>{Key(1)});
  EXPECT_TRUE(watch.Lost(0.44).empty());
  EXPECT_EQ(watch.Lost(0.45), std::vector<WriterKey>{Key(2)});
  EXPECT_TRUE(watch.Lost(10.0).empty()) << "each silence is reported once";
  // Writer 1 missed its deadline at 0.2 and was lost at 0.3; nothing counts after. Writer 2
  // missed the one at 0.35 before its lease ran out at 0.45.
  EXPECT_EQ(watch.deadlines_missed(), 2u);
  EXPECT_EQ(watch.watched(), 0u);
  watch.Heard(Key(1), 20.0);
  EXPECT_EQ(watch.watched(), 1u);
  EXPECT_EQ(watch.deadlines_missed(), 2u) << "a writer heard again starts clean";
  EXPECT_TRUE(watch.Lost(20.2).empty());
  EXPECT_EQ(watch.Lost(20.3), std::vector<WriterKey>{Key(1)});
}

}  // namespace
}  // namespace swarm::comms
