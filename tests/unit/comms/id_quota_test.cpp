// How fast one writer may bring new detection ids: a burst, then a rate; known ids pass free.
#include "swarm/comms/id_quota.hpp"

#include <gtest/gtest.h>

namespace swarm::comms {
namespace {

WriterKey Writer(std::uint8_t n) {
  WriterKey w{};
  w[15] = n;
  return w;
}

TEST(NewIdQuota, AFloodingWriterGetsItsBurstThenItsRateAndNoMore) {
  NewIdQuota q({4.0, 1.0});
  // Given a writer making up a new id every millisecond for 10 s
  int admitted = 0;
  for (int k = 0; k < 10000; ++k) admitted += q.Admit(Writer(1), 1000 + k, 0.001 * k);
  // Then it gets its burst and one a second after that
  EXPECT_GE(admitted, 4 + 9);
  EXPECT_LE(admitted, 4 + 10);
  EXPECT_EQ(q.refused(), static_cast<std::uint64_t>(10000 - admitted));
  // And another writer is untouched by it
  EXPECT_TRUE(q.Admit(Writer(2), 1, 10.0));
}

TEST(NewIdQuota, IdsAlreadyAdmittedPassFreeFromAnyWriter) {
  NewIdQuota q({2.0, 0.001});
  EXPECT_TRUE(q.Admit(Writer(1), 7, 0.0));
  EXPECT_TRUE(q.Admit(Writer(1), 8, 0.0));
  EXPECT_FALSE(q.Admit(Writer(1), 9, 0.0)) << "the bucket is empty";
  // Re-sends, and a new leader relaying known reports, cost nothing
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(q.Admit(Writer(1), 7, 0.0));
  EXPECT_TRUE(q.Admit(Writer(3), 8, 0.0));
}

TEST(NewIdQuota, ParamsAreValidatedWhereAccepted) {
  EXPECT_THROW(NewIdQuota({0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(NewIdQuota({4.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::comms
