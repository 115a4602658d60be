// The leader's rescue dispatch: collections to the nearest free rescuers, a gone rescuer's task
// handed on, a busy or stood-down rescuer left alone (until a fresh pack where packs are
// swapped), and "no rescuer left" said once.
#include "swarm/brain/rescue_dispatcher.hpp"

#include <set>

#include <gtest/gtest.h>

namespace swarm::brain {
namespace {

using types::AgentId;
using types::Mode;

types::Detection Report(std::uint64_t id, double x, double y) {
  types::Detection d;
  d.detection_id = id;
  d.reporter_id = 1;
  d.p_W = {x, y, 0.0};
  return d;
}

RescuerView Rescuer(AgentId id, double x, double y, Mode mode = Mode::kIdle, bool alive = true) {
  RescuerView r;
  r.id = id;
  r.alive = alive;
  r.mode = mode;
  r.p_W = {x, y};
  return r;
}

struct Fixture {
  std::map<std::uint32_t, types::RescueTask> tasks;
  std::map<std::uint64_t, types::Detection> detections;
  std::set<AgentId> gone;
  RescueDispatcher dispatcher{RescueDispatchParams{}};
  DispatchInputs In(std::vector<RescuerView> rescuers, double p = 0.0) {
    DispatchInputs in;
    in.tasks = &tasks;
    in.detections = &detections;
    in.rescuers = std::move(rescuers);
    in.gone = [this](AgentId id) { return gone.count(id) > 0; };
    in.self = 1;
    in.term = 3;
    in.protocol_s = p;
    return in;
  }
  static double Level(const Eigen::Vector2d&, const Eigen::Vector2d&) { return 42.0; }
};

TEST(RescueDispatcher, EachCollectionGoesToTheNearestFreeRescuer) {
  Fixture f;
  // Given two survivors far apart (and a second report of the first), and two rescuers
  f.detections = {{10, Report(10, 0, 500)}, {11, Report(11, 5, 500)}, {12, Report(12, 900, 0)}};
  const Dispatch d =
      f.dispatcher.Step(f.In({Rescuer(7, 0, 400), Rescuer(8, 900, 100)}), Fixture::Level);
  // Then each goes to the rescuer nearer to it, numbered in the leader's term
  ASSERT_EQ(d.dispatched.size(), 2u);
  EXPECT_TRUE(d.reassigned.empty());
  EXPECT_FALSE(d.exhausted);
  for (const auto& task : d.dispatched) {
    EXPECT_EQ(task.term, 3u);
    EXPECT_EQ(task.task_id >> 16, 3u);
    EXPECT_EQ(task.issuer_id, 1);
    EXPECT_DOUBLE_EQ(task.flight_level_m, 42.0);
    const bool north = task.center_W.y() > 250.0;
    EXPECT_EQ(task.rescuer_id, north ? 7 : 8);
    EXPECT_EQ(task.detection_ids.size(), 1u) << "the second report of one survivor is not a task";
  }
  EXPECT_NE(d.dispatched[0].task_id, d.dispatched[1].task_id);
}

TEST(RescueDispatcher, BusyFlyingAndStoodDownRescuersAreNotFree) {
  Fixture f;
  f.detections = {{10, Report(10, 0, 500)}, {12, Report(12, 900, 0)}};
  types::RescueTask open;  // rescuer 7 holds an open task for survivor 10
  open.task_id = 1;
  open.rescuer_id = 7;
  open.status = types::RescueStatus::kDispatched;
  open.detection_ids = {10};
  types::RescueTask spent = open;  // rescuer 9 handed one back
  spent.task_id = 2;
  spent.rescuer_id = 9;
  spent.status = types::RescueStatus::kAborted;
  spent.detection_ids = {};
  f.tasks = {{1, open}, {2, spent}};
  const Dispatch d = f.dispatcher.Step(
      f.In({Rescuer(7, 0, 0), Rescuer(8, 0, 0, Mode::kTransit), Rescuer(9, 0, 0)}), Fixture::Level);
  EXPECT_TRUE(d.dispatched.empty()) << "7 is busy, 8 is flying, 9 stood down";
  // A rescuer on its way home is free
  const Dispatch home = f.dispatcher.Step(
      f.In({Rescuer(7, 0, 0), Rescuer(8, 0, 0, Mode::kReturnToBase), Rescuer(9, 0, 0)}),
      Fixture::Level);
  ASSERT_EQ(home.dispatched.size(), 1u);
  EXPECT_EQ(home.dispatched[0].rescuer_id, 8);
  EXPECT_EQ(home.dispatched[0].detection_ids, (std::vector<std::uint64_t>{12}));
}

TEST(RescueDispatcher, AGoneRescuersOpenTaskGoesToTheFreeRescuerNearestToIt) {
  Fixture f;
  f.detections = {{10, Report(10, 0, 500)}};
  types::RescueTask open;
  open.task_id = 5;
  open.rescuer_id = 7;
  open.status = types::RescueStatus::kDispatched;
  open.center_W = {0, 500};
  open.detection_ids = {10};
  f.tasks = {{5, open}};
  f.gone = {7};
  const Dispatch d = f.dispatcher.Step(
      f.In({Rescuer(7, 0, 0, Mode::kFailed, false), Rescuer(8, 900, 0), Rescuer(9, 0, 300)}),
      Fixture::Level);
  ASSERT_EQ(d.reassigned.size(), 1u);
  EXPECT_EQ(d.reassigned[0].task_id, 5u);
  EXPECT_EQ(d.reassigned[0].rescuer_id, 9);
  EXPECT_EQ(d.reassigned[0].term, 3u);
  EXPECT_TRUE(d.dispatched.empty()) << "its survivor is in a task already";
}

TEST(RescueDispatcher, NoRescuerLeftIsSaidOnceAfterTheSettlingTime) {
  Fixture f;
  f.detections = {{10, Report(10, 0, 500)}};
  const std::vector<RescuerView> dead = {Rescuer(7, 0, 0, Mode::kFailed, false)};
  EXPECT_FALSE(f.dispatcher.Step(f.In(dead, 10.0), Fixture::Level).exhausted);
  EXPECT_FALSE(f.dispatcher.Step(f.In(dead, 11.9), Fixture::Level).exhausted);
  const auto said = f.dispatcher.Step(f.In(dead, 12.0), Fixture::Level).exhausted;
  ASSERT_TRUE(said);
  EXPECT_EQ(*said, 1u);
  EXPECT_FALSE(f.dispatcher.Step(f.In(dead, 20.0), Fixture::Level).exhausted) << "once";
}

TEST(RescueDispatcher, WherePacksAreSwappedASpentRescuerIsBackOnAFreshOne) {
  Fixture f;
  f.dispatcher = RescueDispatcher{RescueDispatchParams{15.0, 100.0, 2.0, true}};
  f.detections = {{10, Report(10, 0, 500)}};
  types::RescueTask spent;  // rescuer 9, the only one, handed its task back
  spent.task_id = 2;
  spent.rescuer_id = 9;
  spent.status = types::RescueStatus::kAborted;
  f.tasks = {{2, spent}};
  // Landed on its spent pack it is stood down, but not for good: no "no rescuer left"
  for (double p : {10.0, 20.0, 60.0}) {
    const Dispatch d =
        f.dispatcher.Step(f.In({Rescuer(9, 0, 0, Mode::kLanded)}, p), Fixture::Level);
    EXPECT_TRUE(d.dispatched.empty());
    EXPECT_FALSE(d.exhausted) << p;
  }
  // On a fresh pack (idle again) it is given the survivor
  const Dispatch d = f.dispatcher.Step(f.In({Rescuer(9, 0, 0, Mode::kIdle)}, 61.0), Fixture::Level);
  ASSERT_EQ(d.dispatched.size(), 1u);
  EXPECT_EQ(d.dispatched[0].rescuer_id, 9);
  // Dead, it is no rescuer left
  f.tasks = {{2, spent}};
  RescueDispatcher fresh{RescueDispatchParams{15.0, 100.0, 2.0, true}};
  const std::vector<RescuerView> dead = {Rescuer(9, 0, 0, Mode::kFailed, false)};
  EXPECT_FALSE(fresh.Step(f.In(dead, 100.0), Fixture::Level).exhausted);
  EXPECT_TRUE(fresh.Step(f.In(dead, 102.0), Fixture::Level).exhausted);
}

TEST(RescueDispatcher, ParamsAreValidatedWhereAccepted) {
  RescueDispatchParams p;
  p.collection_radius_m = 0.0;
  EXPECT_THROW(RescueDispatcher{p}, std::invalid_argument);
  std::string error;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NE(error.find("collection_radius_m"), std::string::npos) << error;
}

}  // namespace
}  // namespace swarm::brain
