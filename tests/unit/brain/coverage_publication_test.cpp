// What a searcher's brain publishes of its coverage: windows of its own new sweeps, snapshots
// each republish period and when a member or a leader is new, nothing for what it merged.
#include <gtest/gtest.h>

#include "swarm/brain/brain.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/planning/geometry.hpp"

namespace swarm::brain {
namespace {

mission::Scenario Load(const std::string& name) {
  return mission::LoadScenarioFile(std::string(SWARM_SOURCE_DIR) + "/tools/scenarios/" + name);
}

std::vector<types::CoverageState> Tick(Brain* b, double t) {
  Outbox out;
  VehicleView v;
  b->Tick(v, t, &out);
  return out.coverage;
}

void Look(Brain* b, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double t) {
  Outbox out;
  b->OnLook(planning::Rectangle(lo, hi), {}, planning::DetectionRates{0.0, 0.1, false}, t, &out);
}

TEST(CoveragePublication, WindowsOfOwnSweepsSnapshotsOfEverythingEachRepublishPeriod) {
  auto sc = Load("small_3.yaml");
  sc.time_scale = 1.0;  // protocol time is mission time
  BrainParams params;
  Brain a(sc, sc.agents[0].id, 1, params, 1), b(sc, sc.agents[1].id, 1, params, 2);
  // Past the first republish: nothing swept yet, so nothing to say.
  EXPECT_TRUE(Tick(&a, 0.05).empty());
  EXPECT_TRUE(Tick(&a, 1.1).empty()) << "an empty grid is not published";
  EXPECT_TRUE(Tick(&b, 0.05).empty());
  EXPECT_TRUE(Tick(&b, 1.1).empty());

  const Eigen::Vector2d o = a.coverage().origin_W();
  Look(&a, o, o + Eigen::Vector2d(40, 40), 1.15);
  auto sent = Tick(&a, 1.35);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_FALSE(sent[0].IsSnapshot());
  EXPECT_LT(sent[0].swept_bits.size(), a.coverage().bits().size() / 4);
  b.OnCoverage(sent[0], 1.36);
  EXPECT_EQ(b.coverage().bits(), a.coverage().bits()) << "the window carries every new cell";
  EXPECT_TRUE(Tick(&b, 1.37).empty()) << "what b merged is not b's to repeat at once";
  EXPECT_TRUE(Tick(&a, 1.6).empty()) << "nothing new: nothing sent before the republish";

  // A window that b misses: b holds it after a's next snapshot, within a republish period.
  Look(&a, o + Eigen::Vector2d(100, 0), o + Eigen::Vector2d(140, 40), 1.7);
  sent = Tick(&a, 1.8);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_FALSE(sent[0].IsSnapshot());
  EXPECT_NE(b.coverage().bits(), a.coverage().bits());
  sent = Tick(&a, 2.25);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_TRUE(sent[0].IsSnapshot()) << "one republish period after the last";
  b.OnCoverage(sent[0], 2.26);
  EXPECT_EQ(b.coverage().bits(), a.coverage().bits());
  EXPECT_GT(sent[0].seq, 0u);

  // A member new to a: its next sample is a snapshot, so the newcomer has the map at once.
  types::AgentState s;
  s.agent_id = sc.agents[2].id;
  s.incarnation = 1;
  s.seq = 1;
  s.mode = types::Mode::kIdle;
  Outbox out;
  a.OnState(s, 2.5, &out);
  sent = Tick(&a, 2.55);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_TRUE(sent[0].IsSnapshot());
  EXPECT_TRUE(Tick(&a, 2.8).empty());
}

}  // namespace
}  // namespace swarm::brain
