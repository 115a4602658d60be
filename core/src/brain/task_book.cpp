// The rescue tasks as one agent knows them: see task_book.hpp.
#include "swarm/brain/task_book.hpp"

#include <algorithm>

#include "swarm/brain/rescue_dispatcher.hpp"

namespace swarm::brain {

// The task's later word wins: a higher term; in one term, a higher revision (each update is
// one more than the last its writer knew of). Only two updates made from the same revision
// (the leader and the rescuer at once) fall back to their times, clocks that may disagree.
bool TaskNewer(const types::RescueTask& a, const types::RescueTask& b) {
  if (a.term != b.term) return a.term > b.term;
  if (a.revision != b.revision) return a.revision > b.revision;
  if (a.mission_time_s != b.mission_time_s) return a.mission_time_s > b.mission_time_s;
  return static_cast<int>(a.status) > static_cast<int>(b.status);
}

bool TaskBook::Hear(const types::RescueTask& r) {
  const auto it = tasks_.find(r.task_id);
  if (it != tasks_.end() && !TaskNewer(r, it->second)) return false;
  if (it != tasks_.end() && Finished(it->second.status) && !Finished(r.status)) return false;
  tasks_[r.task_id] = r;
  return true;
}

types::RescueTask TaskBook::Say(types::RescueTask task, types::RescueStatus status, double t) {
  task.status = status;
  task.mission_time_s = t;
  const auto known = tasks_.find(task.task_id);
  task.revision =
      (known != tasks_.end() ? std::max(known->second.revision, task.revision) : task.revision) + 1;
  tasks_[task.task_id] = task;
  return task;
}

std::optional<types::RescueTask> TaskBook::Next() const {
  for (const auto& [id, task] : tasks_) {
    if (task.rescuer_id == self_ && !Finished(task.status) && !served_.count(id)) return task;
  }
  return std::nullopt;
}

const types::RescueTask* TaskBook::Flying() const {
  if (!flying_) return nullptr;
  const auto it = tasks_.find(*flying_);
  return it == tasks_.end() ? nullptr : &it->second;
}

types::RescueTask TaskBook::Served() {
  const std::uint32_t id = *flying_;
  served_.insert(id);
  flying_.reset();
  return tasks_.at(id);
}

std::vector<types::RescueTask> TaskBook::ToRepeat(bool leader) const {
  std::vector<types::RescueTask> out;
  for (const auto& [id, task] : tasks_) {
    const bool mine = task.rescuer_id == self_ && task.status != types::RescueStatus::kDispatched;
    const bool open_dispatch = leader && task.status == types::RescueStatus::kDispatched;
    if (mine || open_dispatch) out.push_back(task);
  }
  return out;
}

}  // namespace swarm::brain
