// The rescue tasks as one agent knows them: the latest word on each (a later term, then a
// later revision), never a finished task reopened; the one it flies and those it has served;
// and each update it says, one revision past any it knows. Pure bookkeeping: the flight to a
// task is the brain's, the dispatch the leader's (RescueDispatcher).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "swarm/types/messages.hpp"

namespace swarm::brain {

/// Whether `a` is a later word on its task than `b`: a higher term; in one term, a higher
/// revision; only two updates made from the same revision fall back to their times, then to
/// the further status.
bool TaskNewer(const types::RescueTask& a, const types::RescueTask& b);

class TaskBook {
 public:
  explicit TaskBook(types::AgentId self) : self_(self) {}

  /// A task heard: kept when it is the later word and reopens no finished task.
  /// @returns whether it was kept.
  bool Hear(const types::RescueTask& r);
  /// `task` set to `status` at mission time t, one revision past any the book knows of it:
  /// kept, and returned to be published.
  types::RescueTask Say(types::RescueTask task, types::RescueStatus status, double t);

  /// The first open task given to this agent that it has not served yet.
  std::optional<types::RescueTask> Next() const;
  /// This agent flies task `id` now.
  void Fly(std::uint32_t id) { flying_ = id; }
  /// The task flown, if any (and known).
  const types::RescueTask* Flying() const;
  std::optional<std::uint32_t> flying_id() const { return flying_; }
  /// It flies no task any more (handed on, or back).
  void Drop() { flying_.reset(); }
  /// The task flown is delivered: served, and no longer flown. @returns it.
  types::RescueTask Served();
  /// What is said again each republish period: this agent's own tasks past their dispatch,
  /// and (by the leader) every dispatch still open.
  std::vector<types::RescueTask> ToRepeat(bool leader) const;

  const std::map<std::uint32_t, types::RescueTask>& tasks() const { return tasks_; }

 private:
  types::AgentId self_;
  std::map<std::uint32_t, types::RescueTask> tasks_;
  std::set<std::uint32_t> served_;
  std::optional<std::uint32_t> flying_;
};

}  // namespace swarm::brain
