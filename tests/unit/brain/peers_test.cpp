// The swarm as one agent hears it: a state counts once (and is kept), a replay does not; a
// searcher searches while its state says so with charge to go on; a transport loss is recent
// only for a while, and lost is not alive.
#include "swarm/brain/peers.hpp"

#include <gtest/gtest.h>

#include "support/fixtures.hpp"

namespace swarm::brain {
namespace {

using types::Mode;

types::AgentState Searcher(types::AgentId id, std::uint32_t seq, double soc = 0.9) {
  return testing::StateOf(id).Incarnation(1).Seq(seq).Mode(Mode::kSearch).Battery(soc, 15.0);
}

TEST(Peers, AStateCountsOnceAndIsKept) {
  Peers peers(coordination::MembershipParams{}, 0.3);
  std::vector<coordination::MemberEvent> events;
  EXPECT_TRUE(peers.Hear(Searcher(2, 5), 1.0, &events));
  ASSERT_NE(peers.state(2), nullptr);
  EXPECT_EQ(peers.state(2)->seq, 5u);
  EXPECT_FALSE(peers.Hear(Searcher(2, 4, 0.1), 1.1, &events)) << "an older state is a replay";
  EXPECT_DOUBLE_EQ(peers.state(2)->battery_soc, 0.9) << "and is not kept";
  EXPECT_TRUE(peers.Alive(2));
  EXPECT_EQ(peers.state(3), nullptr);
  EXPECT_FALSE(peers.Alive(3)) << "never heard";
}

TEST(Peers, ASearcherSearchesWhileItsStateSaysSoWithChargeToGoOn) {
  Peers peers(coordination::MembershipParams{}, 0.3);
  std::vector<coordination::MemberEvent> events;
  peers.Hear(Searcher(2, 1), 1.0, &events);
  EXPECT_TRUE(peers.Searching(2));
  peers.Hear(Searcher(2, 2, 0.2), 1.1, &events);
  EXPECT_FALSE(peers.Searching(2)) << "below the low-battery charge";
  types::AgentState home = Searcher(2, 3);
  home.mode = Mode::kReturnToBase;
  peers.Hear(home, 1.2, &events);
  EXPECT_FALSE(peers.Searching(2));
  types::AgentState rescuer = Searcher(4, 1);
  rescuer.role = types::Role::kRescue;
  peers.Hear(rescuer, 1.2, &events);
  EXPECT_FALSE(peers.Searching(4)) << "a rescuer does not search";
}

TEST(Peers, ATransportLossIsRecentForAWhileAndLostIsNotAlive) {
  Peers peers(coordination::MembershipParams{}, 0.3);
  std::vector<coordination::MemberEvent> events;
  peers.Hear(Searcher(2, 1), 10.0, &events);
  peers.TransportLost(2, 10.3, &events);
  EXPECT_FALSE(peers.Alive(2));
  EXPECT_TRUE(peers.RecentlyLost(2, 10.5, 0.6)) << "silent 0.5 s of the 0.6 allowed";
  EXPECT_FALSE(peers.RecentlyLost(2, 10.7, 0.6));
  EXPECT_FALSE(peers.RecentlyLost(3, 10.5, 0.6)) << "never heard: not lost";
}

}  // namespace
}  // namespace swarm::brain
