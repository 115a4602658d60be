// The ground station's --until conditions and roster bookkeeping.
#include "roster.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

namespace swarm::gs {
namespace {

mission::Scenario TwoAgents() {
  return mission::ParseScenario(R"(name: t
area: {x_min_m: 0, y_min_m: 0, x_max_m: 100, y_max_m: 100}
base_enu_m: [50, 0]
agents:
  - {id: 1, role: search, start_enu_m: [10, 10, 0]}
  - {id: 2, role: search, start_enu_m: [20, 10, 0]}
)",
                                "t.yaml");
}

types::AgentState State(types::AgentId id, uint32_t seq) {
  return testing::StateOf(id).Incarnation(1).Seq(seq);
}

TEST(UntilTest, ParsesEveryClause) {
  std::string error;
  const auto u = ParseUntil("all-discovered,discovered>=3,lost>=1,elapsed>=2.5", &error);
  ASSERT_TRUE(u) << error;
  ASSERT_EQ(u->size(), 4u);
  EXPECT_EQ((*u)[0].kind, UntilClause::Kind::kAllDiscovered);
  EXPECT_EQ((*u)[1].kind, UntilClause::Kind::kDiscoveredAtLeast);
  EXPECT_DOUBLE_EQ((*u)[1].value, 3.0);
  EXPECT_EQ((*u)[2].kind, UntilClause::Kind::kLostAtLeast);
  EXPECT_DOUBLE_EQ((*u)[3].value, 2.5);
}

TEST(UntilTest, RejectsNonsenseWithTheClause) {
  std::string error;
  EXPECT_FALSE(ParseUntil("found>=3", &error));
  EXPECT_EQ(error, "--until: unknown quantity 'found' (discovered, lost, elapsed)");
  EXPECT_FALSE(ParseUntil("lost>=x", &error));
  EXPECT_EQ(error, "--until: 'lost>=x' needs a non-negative number after >=");
  EXPECT_FALSE(ParseUntil("soon", &error));
  EXPECT_FALSE(ParseUntil("", &error));
}

TEST(RosterTest, AllDiscoveredNeedsEveryScenarioAgent) {
  const auto sc = TwoAgents();
  Roster r(sc, coordination::MembershipParams{});
  std::string error;
  const auto until = *ParseUntil("all-discovered", &error);
  std::vector<coordination::MemberEvent> ev;
  EXPECT_FALSE(r.Holds(until, 0.0));
  r.OnState(State(1, 1), 0.0, &ev);
  EXPECT_FALSE(r.Holds(until, 0.0));
  r.OnState(State(2, 1), 0.1, &ev);
  EXPECT_TRUE(r.Holds(until, 0.1));
  EXPECT_EQ(r.discovered(), 2u);
}

TEST(RosterTest, LostCountsAndRendering) {
  const auto sc = TwoAgents();
  Roster r(sc, coordination::MembershipParams{});
  std::vector<coordination::MemberEvent> ev;
  r.OnState(State(1, 1), 0.0, &ev);
  r.OnState(State(2, 1), 0.0, &ev);
  r.OnTransportLost(2, 0.2, &ev);
  EXPECT_EQ(r.lost(), 1u);
  std::string error;
  EXPECT_TRUE(r.Holds(*ParseUntil("lost>=1", &error), 0.2));
  const std::string table = r.Render(0.3, 0.3);
  EXPECT_NE(table.find("2/2 discovered, 1 active, 1 lost"), std::string::npos) << table;
  EXPECT_NE(table.find("lost"), std::string::npos);
  const auto j = r.ToJson(0.3);
  EXPECT_EQ(j[1]["status"], "lost");
  EXPECT_EQ(j[0]["status"], "alive");
}

}  // namespace
}  // namespace swarm::gs
