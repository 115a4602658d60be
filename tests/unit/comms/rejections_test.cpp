// Rejected samples are reported at once, then at most once a period per topic, with counts.
#include "swarm/comms/rejections.hpp"

#include <gtest/gtest.h>

namespace swarm::comms {
namespace {

TEST(RejectionDigest, TheFirstRejectionIsReportedAtOnceThenOncePerPeriodWithTheCount) {
  RejectionDigest digest(5.0);
  EXPECT_TRUE(digest.Due(0.0).empty());
  digest.Note("swarm/state", "agent_id is 0");
  auto due = digest.Due(1.0);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].Text(), "rejected 1 swarm/state sample; last: agent_id is 0");
  for (int i = 0; i < 1000; ++i) digest.Note("swarm/state", "health outside [0, 1]");
  EXPECT_TRUE(digest.Due(3.0).empty());  // within the period: held
  due = digest.Due(6.0);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].count, 1000u);
  EXPECT_EQ(due[0].total, 1001u);
  EXPECT_EQ(due[0].Text(),
            "rejected 1000 swarm/state samples (1001 in all); last: health outside [0, 1]");
  EXPECT_TRUE(digest.Due(20.0).empty());  // nothing new: nothing said
  EXPECT_EQ(digest.total(), 1001u);
}

TEST(RejectionDigest, TopicsAreReportedIndependently) {
  RejectionDigest digest(5.0);
  digest.Note("swarm/state", "a");
  ASSERT_EQ(digest.Due(0.0).size(), 1u);
  digest.Note("swarm/election", "b");
  digest.Note("swarm/state", "c");
  const auto due = digest.Due(1.0);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].topic, "swarm/election");
  EXPECT_EQ(digest.Due(5.0).at(0).topic, "swarm/state");
}

}  // namespace
}  // namespace swarm::comms
