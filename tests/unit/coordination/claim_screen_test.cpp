// The edge's memory of each agent's term: replays and forgeries that go back in term are
// caught; what honest agents do (elections, a cut-off leader, a restart) passes.
#include "swarm/coordination/claim_screen.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

namespace swarm::coordination {
namespace {

types::AgentState State(types::AgentId id, std::uint32_t incarnation, std::uint32_t term) {
  return testing::StateOf(id).Incarnation(incarnation).Term(term);
}

types::ElectionMessage Leader(types::AgentId id, std::uint32_t term) {
  return {id, types::ElectionKind::kLeader, term, id, false, 0.5, 0.0};
}

// The writer agent `id` genuinely writes from; a forger's writer is another.
WriterId Genuine(types::AgentId id) {
  WriterId w{};
  w[0] = static_cast<std::uint8_t>(id);
  return w;
}
WriterId Forger() {
  WriterId w{};
  w.fill(0xee);
  return w;
}

TEST(ClaimScreen, TermsThatRiseOrHoldPass) {
  ClaimScreen screen;
  for (std::uint32_t term : {0u, 0u, 1u, 1u, 4u, 9u}) {
    EXPECT_FALSE(screen.Check(State(3, 77, term), Genuine(3))) << term;
  }
  for (std::uint32_t term : {2u, 2u, 5u})
    EXPECT_FALSE(screen.Check(Leader(3, term), Genuine(3))) << term;
}

TEST(ClaimScreen, AStateGoingBackInTermIsRejectedWithTheTerms) {
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(State(3, 77, 6), Genuine(3)));
  const auto why = screen.Check(State(3, 77, 2), Genuine(3));
  ASSERT_TRUE(why);
  EXPECT_EQ(*why, "agent 3 states term 2 after term 6 in the same run (a replay or a forgery)");
  // The record is not moved back by the rejected sample.
  EXPECT_TRUE(screen.Check(State(3, 77, 5), Genuine(3)));
  EXPECT_FALSE(screen.Check(State(3, 77, 6), Genuine(3)));
}

TEST(ClaimScreen, AReplayedLeaderClaimOfAnOlderTermIsRejected) {
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(Leader(4, 2), Genuine(4)));
  ASSERT_FALSE(screen.Check(Leader(4, 7), Genuine(4)));
  const auto why = screen.Check(Leader(4, 2), Genuine(4));
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("claims to lead term 2 after leading term 7"), std::string::npos) << *why;
}

TEST(ClaimScreen, OtherElectionMessagesAreTheElectionsBusiness) {
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(Leader(4, 7), Genuine(4)));
  // A vote or a pre-vote reply may carry an older or a newer term than the sender's own.
  types::ElectionMessage vote{4, types::ElectionKind::kVote, 1, 2, false, 0.5, 0.0};
  EXPECT_FALSE(screen.Check(vote, Genuine(4)));
  types::ElectionMessage reply{4, types::ElectionKind::kPreVoteReply, 3, 2, true, 0.5, 0.0};
  EXPECT_FALSE(screen.Check(reply, Genuine(4)));
}

TEST(ClaimScreen, ACutOffLeaderAssertingItsOldTermToAgentsThatMovedOnPasses) {
  // Agent 1 led term 3 and was cut off; the others elected agent 2 in term 4. Agent 1 never
  // heard of term 4: its claim of term 3 goes back in nobody's own record.
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(Leader(1, 3), Genuine(1)));
  ASSERT_FALSE(screen.Check(State(1, 10, 3), Genuine(1)));
  ASSERT_FALSE(screen.Check(Leader(2, 4), Genuine(2)));
  ASSERT_FALSE(screen.Check(State(2, 20, 4), Genuine(2)));
  EXPECT_FALSE(screen.Check(Leader(1, 3), Genuine(1)));
  EXPECT_FALSE(screen.Check(State(1, 10, 3), Genuine(1)));
}

TEST(ClaimScreen, ARestartStartsTheRecordAgain) {
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(State(5, 1, 8), Genuine(5)));
  ASSERT_FALSE(screen.Check(Leader(5, 8), Genuine(5)));
  // A new incarnation starts at term 0 and learns the swarm's term again.
  EXPECT_FALSE(screen.Check(State(5, 2, 0), Genuine(5)));
  EXPECT_FALSE(screen.Check(State(5, 2, 8), Genuine(5)));
  EXPECT_FALSE(screen.Check(Leader(5, 3), Genuine(5)));
}

TEST(ClaimScreen, AgentsAreJudgedEachOnTheirOwnRecord) {
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(State(1, 1, 9), Genuine(1)));
  EXPECT_FALSE(screen.Check(State(2, 1, 1), Genuine(2)));
  EXPECT_TRUE(screen.Check(State(1, 1, 8), Genuine(1)));
}

TEST(ClaimScreen, AForgedStateCopyingAnAgentNeverMakesItsGenuineStatesLookReplayed) {
  // Given agent 3 stating term 2 from its own writer
  ClaimScreen screen;
  ASSERT_FALSE(screen.Check(State(1, 11, 2), Genuine(1)));
  ASSERT_FALSE(screen.Check(State(3, 77, 2), Genuine(3)));
  // When a forger copies its id and incarnation with a huge term, the sample is out of reach
  const auto why = screen.Check(State(3, 77, types::kMaxTerm - 1), Forger());
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("more than 16 above the swarm's term 2"), std::string::npos) << *why;
  // and one within reach moves the forger's own record only
  EXPECT_FALSE(screen.Check(State(3, 77, 9), Forger()));
  // Then agent 3's genuine states still pass, term 2 and on
  EXPECT_FALSE(screen.Check(State(3, 77, 2), Genuine(3)));
  EXPECT_FALSE(screen.Check(State(3, 77, 3), Genuine(3)));
  // and the forger's record is judged on its own: going back from 9 is a replay there
  EXPECT_TRUE(screen.Check(State(3, 77, 4), Forger()));
}

TEST(ClaimScreen, ATermNearTheBoundIsOutOfReachAndTheElectionGoesOn) {
  // Given a swarm in term 5 (three agents stating it)
  ClaimScreen screen;
  screen.SetOwnTerm(5);
  for (int i : {1, 2, 3}) {
    const auto id = static_cast<types::AgentId>(i);
    ASSERT_FALSE(screen.Check(State(id, id, 5), Genuine(id)));
  }
  // When an insider claims to lead a term just under the bound, or at it
  for (std::uint32_t term : {types::kMaxTerm - 1, types::kMaxTerm, 1u << 29, 22u}) {
    EXPECT_TRUE(screen.Check(Leader(2, term), Genuine(2))) << term;
    types::ElectionMessage ask{2, types::ElectionKind::kRequestVote, term, 2, false, 0.5, 0.0};
    EXPECT_TRUE(screen.Check(ask, Genuine(2))) << term;
    types::Allocation a;
    a.issuer_id = 2;
    a.term = term;
    EXPECT_TRUE(screen.Check(a)) << term;
  }
  // Then the next honest elections still pass: term 6, a few split votes later term 9, and a
  // member that missed some elections catching up to 21
  EXPECT_FALSE(screen.Check(Leader(1, 6), Genuine(1)));
  EXPECT_FALSE(screen.Check(Leader(3, 9), Genuine(3)));
  EXPECT_FALSE(screen.Check(Leader(3, 21), Genuine(3)));
}

TEST(ClaimScreen, OneInsiderCannotMoveTheSwarmsReference) {
  // Given agents 1, 2 and 3 in term 4 and an insider, agent 4
  ClaimScreen screen;
  for (int i : {1, 2, 3}) {
    const auto id = static_cast<types::AgentId>(i);
    ASSERT_FALSE(screen.Check(State(id, id, 4), Genuine(id)));
  }
  // When the insider states every term in reach, again and again
  for (int round = 0; round < 100; ++round) {
    screen.Check(State(4, 4, screen.ReferenceTerm() + 16), Genuine(4));
  }
  // Then the reference stays the honest median, and its claims stay bounded by it
  EXPECT_EQ(screen.ReferenceTerm(), 4u);
  EXPECT_TRUE(screen.Check(Leader(4, 21), Genuine(4)));
  EXPECT_FALSE(screen.Check(Leader(4, 20), Genuine(4)));
}

TEST(ClaimScreen, AProcessThatStartsLateLearnsTheSwarmsTermFromItsFirstState) {
  // Given a swarm that held 40 elections before this process started
  ClaimScreen screen;
  EXPECT_FALSE(screen.Check(State(2, 2, 40), Genuine(2)));
  // Then the others' states and claims in that term pass, and the reference follows
  EXPECT_FALSE(screen.Check(State(1, 1, 40), Genuine(1)));
  EXPECT_FALSE(screen.Check(Leader(1, 41), Genuine(1)));
  EXPECT_EQ(screen.ReferenceTerm(), 40u);
}

TEST(ClaimScreen, ParamsAreValidatedWhereAccepted) {
  ClaimScreenParams p;
  p.term_window = 0;
  EXPECT_THROW(ClaimScreen{p}, std::invalid_argument);
  std::string error;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NE(error.find("term_window"), std::string::npos);
}

}  // namespace
}  // namespace swarm::coordination
