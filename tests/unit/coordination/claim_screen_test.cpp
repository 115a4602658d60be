// The edge's memory of each agent's term: replays and forgeries that go back in term are
// caught; what honest agents do (elections, a cut-off leader, a restart) passes.
#include "swarm/coordination/claim_screen.hpp"

#include <gtest/gtest.h>

namespace swarm::coordination {
namespace {

types::AgentState State(types::AgentId id, std::uint32_t incarnation, std::uint32_t term) {
  types::AgentState s;
  s.agent_id = id;
  s.incarnation = incarnation;
  s.term = term;
  return s;
}

types::ElectionMessage Leader(types::AgentId id, std::uint32_t term) {
  return {id, types::ElectionKind::kLeader, term, id, false, 0.5, 0.0};
}

TEST(ClaimScreen, TermsThatRiseOrHoldPass) {
  ClaimScreen screen;
  for (std::uint32_t term : {0u, 0u, 1u, 1u, 4u, 9u}) {
    EXPECT_FALSE(screen.Check(State(3, 77, term))) << term;
  }
  for (std::uint32_t term : {2u, 2u, 5u}) EXPECT_FALSE(screen.Check(Leader(3, term))) << term;
}

TEST(ClaimScreen, AStateGoingBackInTermIsRejectedWithTheTerms) {
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(State(3, 77, 6)));
  const auto why = screen.Check(State(3, 77, 2));
  ASSERT_TRUE(why);
  EXPECT_EQ(*why, "agent 3 states term 2 after term 6 in the same run (a replay or a forgery)");
  // The record is not moved back by the rejected sample.
  EXPECT_TRUE(screen.Check(State(3, 77, 5)));
  EXPECT_FALSE(screen.Check(State(3, 77, 6)));
}

TEST(ClaimScreen, AReplayedLeaderClaimOfAnOlderTermIsRejected) {
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(Leader(4, 2)));
  ASSERT_FALSE(screen.Check(Leader(4, 7)));
  const auto why = screen.Check(Leader(4, 2));
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("claims to lead term 2 after leading term 7"), std::string::npos) << *why;
}

TEST(ClaimScreen, OtherElectionMessagesAreTheElectionsBusiness) {
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(Leader(4, 7)));
  // A vote or a pre-vote reply may carry an older or a newer term than the sender's own.
  types::ElectionMessage vote{4, types::ElectionKind::kVote, 1, 2, false, 0.5, 0.0};
  EXPECT_FALSE(screen.Check(vote));
  types::ElectionMessage reply{4, types::ElectionKind::kPreVoteReply, 3, 2, true, 0.5, 0.0};
  EXPECT_FALSE(screen.Check(reply));
}

TEST(ClaimScreen, ACutOffLeaderAssertingItsOldTermToAgentsThatMovedOnPasses) {
  // Agent 1 led term 3 and was cut off; the others elected agent 2 in term 4. Agent 1 never
  // heard of term 4: its claim of term 3 goes back in nobody's own record.
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(Leader(1, 3)));
  ASSERT_FALSE(screen.Check(State(1, 10, 3)));
  ASSERT_FALSE(screen.Check(Leader(2, 4)));
  ASSERT_FALSE(screen.Check(State(2, 20, 4)));
  EXPECT_FALSE(screen.Check(Leader(1, 3)));
  EXPECT_FALSE(screen.Check(State(1, 10, 3)));
}

TEST(ClaimScreen, ARestartStartsTheRecordAgain) {
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(State(5, 1, 8)));
  ASSERT_FALSE(screen.Check(Leader(5, 8)));
  // A new incarnation starts at term 0 and learns the swarm's term again.
  EXPECT_FALSE(screen.Check(State(5, 2, 0)));
  EXPECT_FALSE(screen.Check(State(5, 2, 8)));
  EXPECT_FALSE(screen.Check(Leader(5, 3)));
}

TEST(ClaimScreen, AgentsAreJudgedEachOnTheirOwnRecord) {
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(State(1, 1, 9)));
  EXPECT_FALSE(screen.Check(State(2, 1, 1)));
  EXPECT_TRUE(screen.Check(State(1, 1, 8)));
}

}  // namespace
}  // namespace swarm::coordination
