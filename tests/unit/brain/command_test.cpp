// Operator commands in the deterministic mission simulation: hold and resume, abort, return
// to base and land one agent, re-task a searcher, and the refusals.
#include <gtest/gtest.h>

#include "support/fixtures.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/planning/geometry.hpp"
#include "swarm/sim/mission_sim.hpp"

namespace swarm::brain {
namespace {

using types::CommandKind;

mission::Scenario Load(const std::string& name) { return testing::TestScenario(name); }

types::MissionCommand Cmd(CommandKind kind, types::AgentId target, std::uint64_t id) {
  types::MissionCommand c;
  c.kind = kind;
  c.target_id = target;
  c.command_id = id;
  return c;
}

void RunUntil(sim::MissionSim* sim, double t) {
  while (sim->mission_time() < t) sim->Step();
}

Eigen::Vector3d Where(const sim::MissionSim& sim, types::AgentId id) {
  return sim.agent(id).View().p_W;
}

TEST(OperatorCommand, AnAbortTakesOverTheWayHomeOfAnAgentReturningOnItsOwn) {
  sim::MissionSim sim(Load("small_3.yaml"), {}, 3);
  // Given agent 1 flying home because the search is over (not sent home by the operator),
  while (sim.mission_time() < 900.0 && sim.agent(1).brain().mode() != types::Mode::kReturnToBase) {
    sim.Step();
  }
  ASSERT_EQ(sim.agent(1).brain().mode(), types::Mode::kReturnToBase);
  // an abort is the operator's first word to it: accepted, and its way home is planned anew;
  const auto first = sim.Command(Cmd(CommandKind::kAbort, 1, 1));
  ASSERT_EQ(first.size(), 1u);
  EXPECT_TRUE(first[0].accepted);
  EXPECT_EQ(first[0].reason, "");
  EXPECT_TRUE(sim.agent(1).brain().aborted());
  // a second finds it already returning.
  const auto second = sim.Command(Cmd(CommandKind::kReturnToBase, 1, 2));
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].reason, "already returning or landing");
}

TEST(OperatorCommand, HoldFreezesTheSwarmAndResumeFinishesTheMission) {
  sim::MissionSim sim(Load("small_3.yaml"), {}, 3);
  RunUntil(&sim, 80.0);
  const auto acks = sim.Command(Cmd(CommandKind::kPause, types::kNoAgent, 1));
  ASSERT_EQ(acks.size(), 3u);
  for (const auto& a : acks) EXPECT_TRUE(a.accepted) << a.agent_id << ": " << a.reason;
  RunUntil(&sim, 85.0);  // braking from cruise
  std::map<types::AgentId, Eigen::Vector3d> held;
  for (auto id : sim.ids()) held[id] = Where(sim, id);
  const double coverage = sim.tracker().coverage();
  RunUntil(&sim, 125.0);
  for (auto id : sim.ids()) {
    EXPECT_EQ(sim.agent(id).brain().mode(), types::Mode::kHold);
    EXPECT_LT((Where(sim, id) - held[id]).norm(), 2.0) << "agent " << id << " drifts on hold";
  }
  EXPECT_LT(sim.tracker().coverage() - coverage, 0.005) << "a held swarm sweeps nothing";
  EXPECT_TRUE(sim.allocations().empty()) << "nobody re-allocates a held searcher's area";
  // A second hold changes nothing; resume is refused where there is no hold.
  EXPECT_TRUE(sim.Command(Cmd(CommandKind::kPause, 2, 2)).at(0).accepted);
  for (const auto& a : sim.Command(Cmd(CommandKind::kResume, types::kNoAgent, 3))) {
    EXPECT_TRUE(a.accepted);
  }
  const auto again = sim.Command(Cmd(CommandKind::kResume, 1, 4));
  ASSERT_EQ(again.size(), 1u);
  EXPECT_FALSE(again[0].accepted);
  EXPECT_EQ(again[0].reason, "not on hold");
  ASSERT_TRUE(sim.Run(900.0));
  EXPECT_DOUBLE_EQ(sim.tracker().coverage(), 1.0);
  EXPECT_EQ(sim.tracker().TrueSurvivorsFound(), 3);
}

TEST(OperatorCommand, AbortBringsEveryoneHomeAndStopsTheMission) {
  sim::MissionSim sim(Load("small_3.yaml"), {}, 4);
  RunUntil(&sim, 60.0);
  for (const auto& a : sim.Command(Cmd(CommandKind::kAbort, types::kNoAgent, 1))) {
    EXPECT_TRUE(a.accepted) << a.reason;
  }
  const double coverage = sim.tracker().coverage();
  RunUntil(&sim, 260.0);
  for (auto id : sim.ids()) {
    const auto& spec = *sim.scenario().FindAgent(id);
    EXPECT_EQ(sim.agent(id).brain().mode(), types::Mode::kLanded) << "agent " << id;
    EXPECT_LT((Where(sim, id).head<2>() - spec.start_W.head<2>()).norm(), 5.0)
        << "agent " << id << " lands away from its base";
    EXPECT_TRUE(sim.agent(id).brain().aborted());
  }
  EXPECT_TRUE(sim.allocations().empty()) << "an aborted mission re-allocates nothing";
  EXPECT_LT(sim.tracker().coverage(), 1.0);
  // The cameras stay on on the way home (and a cell counts once its corners are seen, which
  // the next leg would have done): some coverage still comes in, but the search is over.
  EXPECT_LT(sim.tracker().coverage() - coverage, 0.25);
  EXPECT_FALSE(sim.tracker().MissionComplete());
  // Nothing is re-tasked into an aborted mission.
  types::MissionCommand retask = Cmd(CommandKind::kRetask, 1, 2);
  retask.region.vertices_W = {{10, 10}, {100, 10}, {100, 100}};
  const auto r = sim.Command(retask);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].accepted);
  EXPECT_EQ(r[0].reason, "the mission is aborted");
}

TEST(OperatorCommand, OneSearcherSentHomeHandsItsAreaToTheOthers) {
  sim::MissionSim sim(Load("small_3.yaml"), {}, 5);
  RunUntil(&sim, 60.0);
  const auto acks = sim.Command(Cmd(CommandKind::kReturnToBase, 2, 1));
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_TRUE(acks[0].accepted);
  ASSERT_TRUE(sim.Run(1200.0));
  EXPECT_DOUBLE_EQ(sim.tracker().coverage(), 1.0);
  EXPECT_EQ(sim.tracker().TrueSurvivorsFound(), 3);
  EXPECT_FALSE(sim.allocations().empty()) << "its cells were re-allocated";
  for (const auto& a : sim.allocations()) {
    for (const auto& as : a.assignments) EXPECT_NE(as.agent_id, 2) << "area given back to 2";
  }
  const auto& spec = *sim.scenario().FindAgent(2);
  EXPECT_EQ(sim.agent(2).brain().mode(), types::Mode::kLanded);
  EXPECT_LT((Where(sim, 2).head<2>() - spec.start_W.head<2>()).norm(), 5.0);
}

TEST(OperatorCommand, LandPutsTheAgentDownWhereItIs) {
  sim::MissionSim sim(Load("small_3.yaml"), {}, 6);
  RunUntil(&sim, 90.0);
  const Eigen::Vector3d at = Where(sim, 3);
  ASSERT_GT(at.z(), 20.0);
  ASSERT_TRUE(sim.Command(Cmd(CommandKind::kLand, 3, 1)).at(0).accepted);
  RunUntil(&sim, 150.0);
  EXPECT_EQ(sim.agent(3).brain().mode(), types::Mode::kLanded);
  EXPECT_LT((Where(sim, 3).head<2>() - at.head<2>()).norm(), 15.0);
  EXPECT_LT(Where(sim, 3).z(), 1.0);
  ASSERT_TRUE(sim.Run(1200.0));
  EXPECT_DOUBLE_EQ(sim.tracker().coverage(), 1.0);
}

TEST(OperatorCommand, ARetaskedSearcherSweepsTheRegionFirst) {
  sim::MissionSim sim(Load("small_3.yaml"), {}, 7);
  RunUntil(&sim, 30.0);
  // Agent 1 starts west: send it to the north-east corner.
  types::MissionCommand c = Cmd(CommandKind::kRetask, 1, 1);
  c.region.vertices_W = {{220, 220}, {300, 220}, {300, 300}, {220, 300}};
  const auto acks = sim.Command(c);
  ASSERT_EQ(acks.size(), 1u);
  ASSERT_TRUE(acks[0].accepted) << acks[0].reason;
  bool inside = false;
  while (sim.mission_time() < 200.0 && !inside) {
    sim.Step();
    inside = planning::Contains(c.region.vertices_W, Where(sim, 1).head<2>());
  }
  EXPECT_TRUE(inside) << "agent 1 never reached the region it was re-tasked to";
  ASSERT_TRUE(sim.Run(1200.0));
  EXPECT_DOUBLE_EQ(sim.tracker().coverage(), 1.0);
  EXPECT_EQ(sim.tracker().TrueSurvivorsFound(), 3);
}

TEST(OperatorCommand, RefusesWhatCannotBeDone) {
  sim::MissionSim sim(Load("case_study.yaml"), {}, 1);
  const auto& sc = sim.scenario();
  types::AgentId rescuer = 0, searcher = 0;
  for (const auto& a : sc.agents) (a.role == types::Role::kRescue ? rescuer : searcher) = a.id;
  ASSERT_NE(rescuer, 0);
  types::MissionCommand c = Cmd(CommandKind::kRetask, rescuer, 1);
  c.region.vertices_W = {{100, 100}, {200, 100}, {200, 200}};
  auto r = sim.Command(c);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].accepted);
  EXPECT_EQ(r[0].reason, "a rescuer carries no sensor");
  c.target_id = searcher;
  c.region.vertices_W = {{100, 100}, {200, 100}};
  EXPECT_EQ(sim.Command(c).at(0).reason, "the region needs at least 3 vertices");
  c.region.vertices_W = {{-900, -900}, {-800, -900}, {-800, -800}};
  EXPECT_EQ(sim.Command(c).at(0).reason, "the region is outside the area");
  EXPECT_FALSE(sim.Command(Cmd(CommandKind::kStart, searcher, 2)).at(0).accepted);
  sim.Crash(searcher);
  EXPECT_TRUE(sim.Command(Cmd(CommandKind::kPause, searcher, 3)).empty()) << "a dead agent acks";
}

}  // namespace
}  // namespace swarm::brain
