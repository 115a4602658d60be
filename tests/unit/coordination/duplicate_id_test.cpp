// Which of two processes claiming one agent id keeps it: every case of the rule.
#include "swarm/coordination/duplicate_id.hpp"

#include <gtest/gtest.h>

namespace swarm::coordination {
namespace {

TEST(DuplicateId, TheNewcomerLeavesAndTheOriginalKeepsItsId) {
  // Given an original that has stated 4000 times and a newcomer that has stated 3 times
  const IdClaim original{4000, 17}, newcomer{3, 99};
  // Then the newcomer leaves and the original stays, whatever the incarnations say
  EXPECT_EQ(JudgeDuplicate(newcomer, original), DuplicateVerdict::kLeave);
  EXPECT_EQ(JudgeDuplicate(original, newcomer), DuplicateVerdict::kKeep);
}

TEST(DuplicateId, OfTwoDuplicatesExactlyOneLeaves) {
  // Every pair of a small space, both ways round: one keeps, the other leaves.
  for (std::uint32_t s1 = 0; s1 < 4; ++s1) {
    for (std::uint32_t s2 = 0; s2 < 4; ++s2) {
      for (std::uint32_t i1 = 0; i1 < 3; ++i1) {
        for (std::uint32_t i2 = 0; i2 < 3; ++i2) {
          if (s1 == s2 && i1 == i2) continue;  // the same process
          const IdClaim a{s1, i1}, b{s2, i2};
          const bool a_leaves = JudgeDuplicate(a, b) == DuplicateVerdict::kLeave;
          const bool b_leaves = JudgeDuplicate(b, a) == DuplicateVerdict::kLeave;
          EXPECT_NE(a_leaves, b_leaves) << s1 << " " << s2 << " " << i1 << " " << i2;
        }
      }
    }
  }
}

}  // namespace
}  // namespace swarm::coordination
