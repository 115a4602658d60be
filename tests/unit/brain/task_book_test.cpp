// The rescue tasks one agent knows: the later word wins and a finished task stays finished;
// each update said goes one revision past any known; the next task is its own open unserved
// one; what is said again is its own tasks past dispatch and, by the leader, open dispatches.
#include "swarm/brain/task_book.hpp"

#include <gtest/gtest.h>

namespace swarm::brain {
namespace {

using types::RescueStatus;

types::RescueTask Task(std::uint32_t id,
                       types::AgentId rescuer,
                       RescueStatus status,
                       std::uint32_t term = 1,
                       std::uint32_t revision = 1) {
  types::RescueTask t;
  t.task_id = id;
  t.rescuer_id = rescuer;
  t.status = status;
  t.term = term;
  t.revision = revision;
  return t;
}

TEST(TaskBook, TheLaterWordWinsAndAFinishedTaskStaysFinished) {
  TaskBook book(7);
  EXPECT_TRUE(book.Hear(Task(1, 7, RescueStatus::kDispatched, 1, 1)));
  EXPECT_FALSE(book.Hear(Task(1, 8, RescueStatus::kDispatched, 1, 1))) << "the same word again";
  EXPECT_TRUE(book.Hear(Task(1, 7, RescueStatus::kEnRoute, 1, 2))) << "a later revision";
  EXPECT_TRUE(book.Hear(Task(1, 8, RescueStatus::kDispatched, 2, 1))) << "a later term";
  EXPECT_TRUE(book.Hear(Task(1, 8, RescueStatus::kDelivered, 2, 2)));
  EXPECT_FALSE(book.Hear(Task(1, 8, RescueStatus::kDispatched, 3, 1))) << "not reopened";
  EXPECT_EQ(book.tasks().at(1).status, RescueStatus::kDelivered);
}

TEST(TaskBook, AnUpdateSaidIsOneRevisionPastAnyKnown) {
  TaskBook book(7);
  book.Hear(Task(1, 7, RescueStatus::kDispatched, 1, 4));
  const auto said =
      book.Say(Task(1, 7, RescueStatus::kDispatched, 1, 2), RescueStatus::kEnRoute, 30.0);
  EXPECT_EQ(said.revision, 5u) << "past the 4 known, not the 2 it was made from";
  EXPECT_EQ(said.status, RescueStatus::kEnRoute);
  EXPECT_DOUBLE_EQ(said.mission_time_s, 30.0);
  EXPECT_EQ(book.tasks().at(1), said);
}

TEST(TaskBook, TheNextTaskIsItsOwnOpenUnservedOne) {
  TaskBook book(7);
  book.Hear(Task(1, 8, RescueStatus::kDispatched));  // another rescuer's
  book.Hear(Task(2, 7, RescueStatus::kAborted));     // finished
  book.Hear(Task(3, 7, RescueStatus::kDispatched));
  book.Hear(Task(4, 7, RescueStatus::kDispatched));
  ASSERT_TRUE(book.Next());
  EXPECT_EQ(book.Next()->task_id, 3u);
  // Flown and delivered: served, so the next is task 4
  book.Fly(3);
  ASSERT_NE(book.Flying(), nullptr);
  EXPECT_EQ(book.Served().task_id, 3u);
  EXPECT_FALSE(book.flying_id());
  EXPECT_EQ(book.Next()->task_id, 4u);
  book.Fly(4);
  book.Drop();
  EXPECT_EQ(book.Flying(), nullptr);
}

TEST(TaskBook, WhatIsSaidAgainIsItsOwnPastDispatchAndTheLeadersOpenDispatches) {
  TaskBook book(7);
  book.Hear(Task(1, 7, RescueStatus::kEnRoute));
  book.Hear(Task(2, 7, RescueStatus::kDispatched));
  book.Hear(Task(3, 8, RescueStatus::kDispatched));
  book.Hear(Task(4, 8, RescueStatus::kArrived));
  auto ids = [](const std::vector<types::RescueTask>& v) {
    std::vector<std::uint32_t> out;
    for (const auto& t : v) out.push_back(t.task_id);
    return out;
  };
  EXPECT_EQ(ids(book.ToRepeat(false)), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(ids(book.ToRepeat(true)), (std::vector<std::uint32_t>{1, 2, 3}));
}

}  // namespace
}  // namespace swarm::brain
