// What an operator command does to one agent, decided from where it stands: the refusals
// (start, an emergency, resume without a hold, a re-task it cannot fly), the answers with
// nothing to do (already on hold, on the ground, already on its way) and the actions.
#include "swarm/brain/operator_commands.hpp"

#include <limits>

#include <gtest/gtest.h>

namespace swarm::brain {
namespace {

using types::CommandKind;

types::MissionCommand Cmd(CommandKind kind) {
  types::MissionCommand c;
  c.kind = kind;
  return c;
}

struct Airborne {
  planning::Polygon area{{0, 0}, {300, 0}, {300, 300}, {0, 300}};
  CommandSituation s;
  Airborne() {
    s.flight = FlightState::kSearchPath;
    s.landed = false;
    s.area = &area;
  }
};

TEST(CommandDecision, StartAndEverythingInAnEmergencyAreRefused) {
  Airborne f;
  EXPECT_EQ(DecideCommand(Cmd(CommandKind::kStart), f.s).action, CommandAction::kNone);
  EXPECT_FALSE(DecideCommand(Cmd(CommandKind::kStart), f.s).reply.accepted);
  f.s.flight = FlightState::kEmergency;
  const auto d = DecideCommand(Cmd(CommandKind::kReturnToBase), f.s);
  EXPECT_EQ(d.action, CommandAction::kNone);
  EXPECT_FALSE(d.reply.accepted);
  EXPECT_NE(d.reply.reason.find("emergency"), std::string::npos);
}

TEST(CommandDecision, PauseHoldsOnceAndResumeNeedsAHold) {
  Airborne f;
  EXPECT_EQ(DecideCommand(Cmd(CommandKind::kPause), f.s).action, CommandAction::kHold);
  EXPECT_FALSE(DecideCommand(Cmd(CommandKind::kResume), f.s).reply.accepted) << "not on hold";
  f.s.op = OperatorState::kHeld;
  const auto again = DecideCommand(Cmd(CommandKind::kPause), f.s);
  EXPECT_EQ(again.action, CommandAction::kNone);
  EXPECT_TRUE(again.reply.accepted);
  EXPECT_EQ(again.reply.reason, "already on hold");
  EXPECT_EQ(DecideCommand(Cmd(CommandKind::kResume), f.s).action, CommandAction::kResume);
}

TEST(CommandDecision, HomeFliesUnlessOnTheGroundOrAlreadyOnItsWay) {
  Airborne f;
  auto d = DecideCommand(Cmd(CommandKind::kAbort), f.s);
  EXPECT_EQ(d.action, CommandAction::kHome);
  EXPECT_TRUE(d.abort && d.fly && d.reply.accepted);
  // Sent home by the operator before and on its way: nothing new to fly
  f.s.op = OperatorState::kStoodDown;
  f.s.going_home = true;
  d = DecideCommand(Cmd(CommandKind::kReturnToBase), f.s);
  EXPECT_FALSE(d.fly);
  EXPECT_EQ(d.reply.reason, "already returning or landing");
  // On its own way home (not the operator's): the operator's command takes it over
  f.s.op = OperatorState::kFree;
  EXPECT_TRUE(DecideCommand(Cmd(CommandKind::kReturnToBase), f.s).fly);
  // On the ground
  f.s.flight = FlightState::kGround;
  f.s.landed = true;
  d = DecideCommand(Cmd(CommandKind::kReturnToBase), f.s);
  EXPECT_TRUE(d.on_ground);
  EXPECT_FALSE(d.fly);
}

TEST(CommandDecision, LandFliesDownUnlessLandedOrLandingAlready) {
  Airborne f;
  EXPECT_TRUE(DecideCommand(Cmd(CommandKind::kLand), f.s).fly);
  f.s.landing_path = true;  // its path ends in a landing
  auto d = DecideCommand(Cmd(CommandKind::kLand), f.s);
  EXPECT_FALSE(d.fly);
  EXPECT_EQ(d.reply.reason, "already landing");
  f.s.landed = true;
  EXPECT_TRUE(DecideCommand(Cmd(CommandKind::kLand), f.s).on_ground);
}

TEST(CommandDecision, ARetaskNeedsASearcherAndARegionInTheArea) {
  Airborne f;
  types::MissionCommand c = Cmd(CommandKind::kRetask);
  c.region.vertices_W = {{100, 100}, {200, 100}, {200, 200}, {100, 200}};
  auto d = DecideCommand(c, f.s);
  EXPECT_EQ(d.action, CommandAction::kRetask);
  EXPECT_TRUE(d.centroid_W.isApprox(Eigen::Vector2d(150, 150)));
  auto refused = [&](const types::MissionCommand& cmd, const CommandSituation& s) {
    const auto r = DecideCommand(cmd, s);
    return r.action == CommandAction::kNone && !r.reply.accepted ? r.reply.reason : "";
  };
  CommandSituation rescuer = f.s;
  rescuer.role = types::Role::kRescue;
  EXPECT_EQ(refused(c, rescuer), "a rescuer carries no sensor");
  CommandSituation aborted = f.s;
  aborted.op = OperatorState::kAborted;
  EXPECT_EQ(refused(c, aborted), "the mission is aborted");
  types::MissionCommand outside = c;
  for (auto& p : outside.region.vertices_W) p += Eigen::Vector2d(1000, 0);
  EXPECT_EQ(refused(outside, f.s), "the region is outside the area");
  types::MissionCommand nan = c;
  nan.region.vertices_W[1].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refused(nan, f.s), "a region vertex is not finite");
  types::MissionCommand line = c;
  line.region.vertices_W.resize(2);
  EXPECT_EQ(refused(line, f.s), "the region needs at least 3 vertices");
}

}  // namespace
}  // namespace swarm::brain
