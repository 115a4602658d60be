// The operator console's state model and map: samples in, roster rows, alerts, mission totals,
// command outcomes and the rasterised map out.
#include <gtest/gtest.h>

#include "console_model.hpp"
#include "map_view.hpp"
#include "support/fixtures.hpp"
#include "swarm/mission/scenario.hpp"

namespace swarm::gs {
namespace {

mission::Scenario Small() { return testing::TestScenario("small_3.yaml"); }

types::AgentState State(types::AgentId id, std::uint32_t seq, double t) {
  return testing::StateOf(id)
      .Incarnation(100u + id)
      .Seq(seq)
      .Time(t)
      .Mode(types::Mode::kSearch)
      .At({100.0, 120.0, 50.0})
      .Velocity({0.0, 8.0, 0.0})
      .Battery(0.8, 15.9)
      .Term(1)
      .Leader(2);
}

int Count(const ConsoleModel& m, const std::string& kind) {
  int n = 0;
  for (const auto& a : m.alerts()) n += a.kind == kind;
  return n;
}

TEST(ConsoleModel, StatesBecomeRosterRowsAndStaleOrForeignOnesAreNot) {
  const auto sc = Small();
  ConsoleModel m(sc, {});
  m.OnState(State(1, 1, 10.0), 0.0);
  auto s2 = State(2, 1, 10.0);
  s2.v_W = {3.0, 4.0, 0.0};
  m.OnState(s2, 0.1);
  m.OnState(State(1, 2, 11.0), 0.2);
  auto stale = State(1, 1, 9.0);
  stale.p_W = {0.0, 0.0, 0.0};
  m.OnState(stale, 0.3);
  auto foreign = State(42, 1, 10.0);
  m.OnState(foreign, 0.3);
  m.Tick(0.3);
  const auto rows = m.Rows(0.4);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[0].heard);
  EXPECT_EQ(rows[0].state.seq, 2u) << "the stale sample replaced the newer one";
  EXPECT_DOUBLE_EQ(rows[0].state.p_W.x(), 100.0);
  EXPECT_NEAR(rows[0].link_age_s, 0.2, 1e-9);
  EXPECT_NEAR(rows[0].heading_rad, M_PI / 2, 1e-9);  // flying north
  EXPECT_NEAR(rows[1].speed_m_s, 5.0, 1e-9);
  EXPECT_TRUE(rows[1].leader);
  EXPECT_FALSE(rows[0].leader);
  EXPECT_FALSE(rows[2].heard);
  EXPECT_EQ(rows[2].task, "never heard");
  EXPECT_EQ(m.rejected().at("swarm/state"), 1u) << "agent 42 is not in the scenario";
  EXPECT_EQ(m.LiveAgents(), (std::vector<types::AgentId>{1, 2}));
  EXPECT_EQ(Count(m, "agent_joined"), 2);
  EXPECT_EQ(Count(m, "leader"), 1);
  EXPECT_DOUBLE_EQ(m.mission_time_s(), 11.0);
}

TEST(ConsoleModel, RaisesTheAlertsAnOperatorNeeds) {
  const auto sc = Small();
  ConsoleModel m(sc, {});
  m.OnState(State(1, 1, 10.0), 0.0);
  m.OnState(State(2, 1, 10.0), 0.0);
  // Low battery: once, however many samples say so.
  for (std::uint32_t k = 2; k < 6; ++k) {
    auto s = State(1, k, 10.0 + k);
    s.battery_soc = 0.2;
    m.OnState(s, 0.1 * k);
  }
  EXPECT_EQ(Count(m, "low_battery"), 1);
  // Leader change.
  auto s = State(2, 2, 20.0);
  s.term = 2;
  s.leader_id = 1;
  m.OnState(s, 0.7);
  auto s1 = State(1, 6, 20.0);
  s1.term = 2;
  s1.leader_id = 1;
  s1.battery_soc = 0.2;
  m.OnState(s1, 0.7);
  EXPECT_EQ(Count(m, "leader"), 2);
  EXPECT_EQ(m.alerts().back().text, "agent 1 leads term 2");
  // A sighting (the agents' candidate event), then the confirmed report, once.
  types::Event cand;
  cand.source_id = 1;
  cand.code = "candidate";
  cand.text = "agent 1 sighted a possible survivor near (60, 240)";
  cand.p_W = {61.0, 239.0, 0.0};
  m.OnEvent(cand, 0.8);
  EXPECT_EQ(m.alerts().back().kind, "detection");
  EXPECT_EQ(m.sightings().size(), 1u);
  types::Detection d;
  d.detection_id = 77;
  d.reporter_id = 1;
  d.p_W = {60.0, 240.0, 0.0};
  d.confidence = 0.97;
  d.looks = 4;
  EXPECT_TRUE(m.OnDetection(d, 0.9));
  EXPECT_FALSE(m.OnDetection(d, 1.0));
  EXPECT_EQ(Count(m, "confirmation"), 1);
  EXPECT_EQ(m.tracker().SurvivorsReported(), 1);
  EXPECT_EQ(m.tracker().TrueSurvivorsFound(), 1) << "survivor 1 of the scenario is there";
  // Re-allocation passes through; what the console raises itself is not repeated.
  types::Event realloc;
  realloc.source_id = 1;
  realloc.severity = types::Severity::kWarning;
  realloc.code = "reallocation";
  realloc.text = "leader 1 re-allocates 40 cells";
  m.OnEvent(realloc, 1.0);
  types::Event leader_ev = realloc;
  leader_ev.code = "leader";
  m.OnEvent(leader_ev, 1.0);
  EXPECT_EQ(Count(m, "reallocation"), 1);
  EXPECT_EQ(Count(m, "leader"), 2);
  // A rescue delivered.
  types::RescueTask r;
  r.task_id = 5;
  r.rescuer_id = 2;
  r.status = types::RescueStatus::kDispatched;
  r.center_W = {60.0, 240.0};
  r.detection_ids = {77};
  m.OnRescue(r, 1.1);
  r.status = types::RescueStatus::kDelivered;
  r.mission_time_s = 30.0;
  m.OnRescue(r, 1.2);
  m.OnRescue(r, 1.3);
  EXPECT_EQ(Count(m, "rescue_delivered"), 1);
  EXPECT_EQ(m.tracker().SurvivorsRescued(), 1);
  // Agent 2 falls silent: lost.
  m.OnState(State(1, 7, 21.0), 2.0);
  m.Tick(2.0);
  m.Tick(3.0);
  EXPECT_EQ(Count(m, "agent_lost"), 1);
  EXPECT_EQ(m.alerts().back().source, 2);
  EXPECT_EQ(m.LiveAgents(), std::vector<types::AgentId>{1});
}

TEST(ConsoleModel, TracksEachCommandToDoneFailedOrTimedOut) {
  const auto sc = Small();
  ConsoleModel m(sc, {}, 5.0);
  m.CommandSent(10, "hold all", {1, 2}, 0.0);
  m.OnCommandAck({1, 10, true, "", 1.0}, 0.1);
  EXPECT_EQ(m.commands().at(10).Overall(), Outcome::kPending);
  m.OnCommandAck({2, 10, true, "", 1.0}, 0.2);
  EXPECT_EQ(m.commands().at(10).Overall(), Outcome::kDone);
  EXPECT_EQ(m.alerts().back().kind, "command_done");

  m.CommandSent(11, "resume 1", {1}, 1.0);
  m.OnCommandAck({1, 11, false, "not on hold", 1.0}, 1.1);
  EXPECT_EQ(m.commands().at(11).Overall(), Outcome::kFailed);
  EXPECT_EQ(m.commands().at(11).targets.at(1).reason, "not on hold");
  EXPECT_EQ(m.alerts().back().kind, "command_failed");

  m.CommandSent(12, "land 3", {3}, 2.0);
  m.Tick(6.9);
  EXPECT_EQ(m.commands().at(12).Overall(), Outcome::kPending);
  m.Tick(7.1);
  EXPECT_EQ(m.commands().at(12).Overall(), Outcome::kTimedOut);
  EXPECT_EQ(m.alerts().back().kind, "command_failed");
  EXPECT_NE(m.alerts().back().text.find("agent 3"), std::string::npos);
  // An ack from an agent a command did not address changes nothing.
  const auto alerts = m.alerts().size();
  m.OnCommandAck({3, 10, false, "?", 1.0}, 7.2);
  EXPECT_EQ(m.alerts().size(), alerts);
  EXPECT_EQ(m.commands().at(10).Overall(), Outcome::kDone);
  // Acks of a command this console never sent: someone else commands the swarm. One warning
  // per command id, however many agents answer it.
  m.OnCommandAck({1, 99, true, "", 1.0}, 7.2);
  m.OnCommandAck({2, 99, true, "", 1.0}, 7.3);
  ASSERT_EQ(m.alerts().size(), alerts + 1);
  EXPECT_EQ(m.alerts().back().kind, "foreign_command");
  EXPECT_NE(m.alerts().back().text.find("never sent"), std::string::npos);
}

TEST(ConsoleModel, CountsAFloodOfRejectedSamplesWithoutBuryingTheFeed) {
  const auto sc = Small();
  ConsoleModel m(sc, {});
  for (int k = 0; k < 250; ++k) m.OnRejected("swarm/detection", "position is NaN", 0.01 * k);
  m.OnRejected("swarm/state", "mode out of range", 3.0);
  EXPECT_EQ(m.rejected().at("swarm/detection"), 250u);
  EXPECT_EQ(m.RejectedTotal(), 251u);
  EXPECT_EQ(Count(m, "rejected"), 4);  // 1st, 100th, 200th of one topic; 1st of the other
}

TEST(MapView, DrawsTheAreaAgentsWithHeadingsAndReports) {
  const auto sc = Small();
  ConsoleModel m(sc, {});
  auto s = State(1, 1, 10.0);
  s.p_W = {150.0, 150.0, 50.0};
  s.v_W = {9.0, 0.0, 0.0};  // east
  m.OnState(s, 0.0);
  types::Detection d;
  d.detection_id = 1;
  d.reporter_id = 1;
  d.p_W = {60.0, 240.0, 0.0};
  m.OnDetection(d, 0.0);
  const MapImage img = RenderMap(m, 60, 20, 0.1);
  ASSERT_EQ(img.width, 60);
  ASSERT_EQ(img.height, 20);
  int c = 0, r = 0;
  ASSERT_TRUE(img.CellOf({150.0, 150.0}, &c, &r));
  EXPECT_EQ(img.at(c, r).glyph, '>');
  EXPECT_EQ(img.at(c, r).style, MapStyle::kAgent);
  EXPECT_EQ(img.at(c + 1, r).glyph, '1');
  ASSERT_TRUE(img.CellOf({60.0, 240.0}, &c, &r));
  EXPECT_EQ(img.at(c, r).glyph, 'X');
  ASSERT_TRUE(img.CellOf({0.0, 300.0}, &c, &r));
  EXPECT_EQ(img.at(c, r).glyph, '+') << "the area's north-west corner";
  ASSERT_TRUE(img.CellOf(sc.base_W, &c, &r));
  EXPECT_EQ(img.at(c, r).glyph, 'B');
  ASSERT_TRUE(img.CellOf({200.0, 200.0}, &c, &r));
  EXPECT_EQ(img.at(c, r).style, MapStyle::kUncovered);
  EXPECT_FALSE(img.CellOf({-500.0, 0.0}, &c, &r));
  // North is up: a row further north is a smaller row number.
  int r_north = 0, r_south = 0;
  ASSERT_TRUE(img.CellOf({150.0, 280.0}, &c, &r_north));
  ASSERT_TRUE(img.CellOf({150.0, 20.0}, &c, &r_south));
  EXPECT_LT(r_north, r_south);
}

TEST(MapView, HeadingGlyphs) {
  EXPECT_EQ(HeadingGlyph(0.0), '>');
  EXPECT_EQ(HeadingGlyph(M_PI / 2), '^');
  EXPECT_EQ(HeadingGlyph(M_PI), '<');
  EXPECT_EQ(HeadingGlyph(-M_PI / 2), 'v');
  EXPECT_EQ(HeadingGlyph(M_PI / 4), '/');
  EXPECT_EQ(HeadingGlyph(3 * M_PI / 4), '\\');
  EXPECT_EQ(HeadingGlyph(2 * M_PI + 0.1), '>');
  EXPECT_EQ(HeadingGlyph(std::nan("")), 'o');
}

}  // namespace
}  // namespace swarm::gs
