// The leader's rescue dispatch: see rescue_dispatcher.hpp.
#include "swarm/brain/rescue_dispatcher.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "swarm/planning/rescue.hpp"

namespace swarm::brain {
namespace {

using types::AgentId;

bool Contains(const std::vector<AgentId>& ids, AgentId id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

// A rescuer that may take a task: on the ground, or flying home.
bool Parked(types::Mode m) {
  return m == types::Mode::kIdle || m == types::Mode::kLanded || m == types::Mode::kReturnToBase;
}

}  // namespace

bool Finished(types::RescueStatus s) {
  return s == types::RescueStatus::kDelivered || s == types::RescueStatus::kAborted;
}

bool RescueDispatchParams::IsValid(std::string* error) const {
  auto positive = [&](const char* field, double v) {
    if (v > 0.0 && std::isfinite(v)) return true;
    if (error) *error = std::string(field) + " must be positive (got " + std::to_string(v) + ")";
    return false;
  };
  return positive("association_m", association_m) &&
         positive("collection_radius_m", collection_radius_m) &&
         positive("exhausted_after_s", exhausted_after_s);
}

RescueDispatcher::RescueDispatcher(RescueDispatchParams params) : params_(params) {
  std::string error;
  if (!params_.IsValid(&error)) throw std::invalid_argument("rescue dispatcher: " + error);
}

// A rescuer on the ground on a fresh pack (it says idle again) takes tasks again.
bool RescueDispatcher::Rearmed(const DispatchInputs& in, AgentId id) const {
  if (!params_.packs_swapped) return false;
  for (const auto& r : in.rescuers) {
    if (r.id == id) return r.alive && r.mode == types::Mode::kIdle;
  }
  return false;
}

// Survivors not in any task yet (one per survivor: reports close together are one), and the
// rescuers that aborted a task (recalled or spent) and are not back on a fresh pack.
RescueDispatcher::Untasked RescueDispatcher::FindUntasked(const DispatchInputs& in) const {
  Untasked u;
  std::vector<Eigen::Vector2d> in_tasks;
  std::set<std::uint64_t> tasked;
  for (const auto& [id, task] : *in.tasks) {
    if (task.status == types::RescueStatus::kAborted) {
      if (!Contains(u.stood_down, task.rescuer_id) && !Rearmed(in, task.rescuer_id)) {
        u.stood_down.push_back(task.rescuer_id);
      }
      continue;
    }
    for (auto d : task.detection_ids) {
      tasked.insert(d);
      const auto it = in.detections->find(d);
      if (it != in.detections->end()) in_tasks.push_back(it->second.p_W.head<2>());
    }
  }
  for (const auto& [id, d] : *in.detections) {
    if (tasked.count(id)) continue;
    const Eigen::Vector2d p = d.p_W.head<2>();
    bool dup = false;
    for (const auto& q : in_tasks) dup = dup || (p - q).norm() <= params_.association_m;
    for (const auto& q : u.points) dup = dup || (p - q).norm() <= params_.association_m;
    if (dup) continue;
    u.points.push_back(p);
    u.ids.push_back(id);
  }
  return u;
}

// Rescuers free to go: alive, parked or on the way home, not stood down, holding no open task;
// with where each one is.
RescueDispatcher::Free RescueDispatcher::FreeRescuers(
    const DispatchInputs& in, const std::vector<AgentId>& stood_down) const {
  Free f;
  for (const auto& r : in.rescuers) {
    if (!r.alive || Contains(stood_down, r.id) || !Parked(r.mode)) continue;
    bool busy = false;
    for (const auto& [id, task] : *in.tasks) {
      busy = busy || (task.rescuer_id == r.id && !Finished(task.status));
    }
    if (busy) continue;
    f.ids.push_back(r.id);
    f.where.push_back(r.p_W);
  }
  return f;
}

Dispatch RescueDispatcher::Step(const DispatchInputs& in, const LevelFn& level) {
  Dispatch out;
  const Untasked u = FindUntasked(in);
  Free free = FreeRescuers(in, u.stood_down);
  // Open tasks whose rescuer is gone go to a free rescuer.
  std::map<std::uint32_t, types::RescueTask> tasks = *in.tasks;
  for (auto& [id, task] : tasks) {
    if (Finished(task.status) || free.ids.empty() || !in.gone(task.rescuer_id)) continue;
    size_t best = 0;
    for (size_t k = 1; k < free.ids.size(); ++k) {
      if ((free.where[k] - task.center_W).norm() < (free.where[best] - task.center_W).norm()) {
        best = k;
      }
    }
    task.rescuer_id = free.ids[best];
    task.issuer_id = in.self;
    task.term = in.term;
    task.status = types::RescueStatus::kDispatched;
    out.reassigned.push_back(task);
    free.ids.erase(free.ids.begin() + static_cast<long>(best));
    free.where.erase(free.where.begin() + static_cast<long>(best));
  }
  out.exhausted = CheckExhausted(in, tasks, u.points.size(), u.stood_down);
  if (u.points.empty() || free.ids.empty()) return out;
  const auto collections = planning::ClusterSurvivors(u.points, params_.collection_radius_m);
  const auto assigned = planning::AssignRescuers(collections, free.where);
  for (size_t k = 0; k < collections.size(); ++k) {
    const auto rescuer = static_cast<size_t>(assigned[k]);
    types::RescueTask task;
    // Unique across leaders: one leader per term, and each numbers its own.
    task.task_id = (in.term << 16) | (++task_counter_ & 0xFFFFu);
    task.issuer_id = in.self;
    task.rescuer_id = free.ids[rescuer];
    task.term = in.term;
    task.center_W = collections[k].center_W;
    task.radius_m = collections[k].radius_m;
    task.flight_level_m = level(free.where[rescuer], task.center_W);
    for (int m : collections[k].members)
      task.detection_ids.push_back(u.ids[static_cast<size_t>(m)]);
    out.dispatched.push_back(task);
  }
  return out;
}

// Survivors wait unserved and no rescuer is left that could ever serve them: each one failed,
// gone, or stood down (spent, or recalled by the operator).
std::optional<std::size_t> RescueDispatcher::CheckExhausted(
    const DispatchInputs& in,
    const std::map<std::uint32_t, types::RescueTask>& tasks,
    std::size_t untasked,
    const std::vector<AgentId>& stood_down) {
  std::size_t unserved = untasked;
  for (const auto& [id, task] : tasks) {
    if (!Finished(task.status) && in.gone(task.rescuer_id)) unserved += 1;
  }
  // Where packs are swapped, a rescuer alive may come back on a fresh one.
  bool able = false;
  for (const auto& r : in.rescuers) {
    able = able || (r.alive && (params_.packs_swapped || !Contains(stood_down, r.id)));
  }
  if (unserved == 0 || able) {
    exhausted_since_p_.reset();
    return std::nullopt;
  }
  if (!exhausted_since_p_) exhausted_since_p_ = in.protocol_s;
  if (exhausted_said_ || in.protocol_s - *exhausted_since_p_ < params_.exhausted_after_s) {
    return std::nullopt;
  }
  exhausted_said_ = true;
  return unserved;
}

}  // namespace swarm::brain
