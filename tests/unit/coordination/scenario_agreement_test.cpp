// Which side of a scenario disagreement leaves: the odd one out, or the later of a tie.
#include "swarm/coordination/scenario_agreement.hpp"

#include <gtest/gtest.h>

namespace swarm::coordination {
namespace {

using V = ScenarioAgreement::Verdict;
constexpr std::uint64_t kOurs = 0x1111, kTheirs = 0x2222;

TEST(ScenarioAgreement, PeersOnTheSameScenarioAgree) {
  ScenarioAgreement a(kOurs);
  EXPECT_EQ(a.Heard(2, kOurs, 10, 10), V::kSame);
  EXPECT_EQ(a.Heard(3, kOurs, 10, 10), V::kSame);
}

TEST(ScenarioAgreement, ANewcomerWithAnotherFileLeavesAndTheSwarmRejectsIt) {
  // Given a newcomer (3 states said) that hears a swarm of two on another scenario
  ScenarioAgreement newcomer(kTheirs);
  EXPECT_EQ(newcomer.Heard(1, kOurs, 4000, 3), V::kLeave) << "a tie: it said less";
  // And the swarm's agents, hearing it, reject it and stay
  ScenarioAgreement member(kOurs);
  EXPECT_EQ(member.Heard(2, kOurs, 4000, 4000), V::kSame);
  EXPECT_EQ(member.Heard(9, kTheirs, 3, 4000), V::kOther);
}

TEST(ScenarioAgreement, TheOddOneOutLeavesWhateverItHasSaid) {
  // Given an agent that has flown long on a file two others disagree with
  ScenarioAgreement a(kOurs);
  EXPECT_EQ(a.Heard(2, kTheirs, 5, 9000), V::kOther) << "one against one: the later leaves";
  EXPECT_EQ(a.Heard(3, kTheirs, 5, 9000), V::kLeave) << "two against one";
}

TEST(ScenarioAgreement, APeerThatChangesItsMindIsCountedOnce) {
  ScenarioAgreement a(kOurs);
  EXPECT_EQ(a.Heard(2, kTheirs, 5, 9000), V::kOther);
  EXPECT_EQ(a.Heard(2, kTheirs, 6, 9000), V::kOther);
  EXPECT_EQ(a.Heard(2, kOurs, 7, 9000), V::kSame);
  EXPECT_EQ(a.Heard(3, kTheirs, 5, 9000), V::kOther);
}

}  // namespace
}  // namespace swarm::coordination
