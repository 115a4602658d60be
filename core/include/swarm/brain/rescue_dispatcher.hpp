// The leader's rescue dispatch. Survivors reported and in no task yet are clustered into
// collections and each given to the nearest free rescuer (alive, parked or on its way home,
// not stood down, holding no open task); an open task whose rescuer is gone goes to the free
// rescuer nearest to it; and when survivors wait with no rescuer left able to fly, that is
// said once, after a settling time, so the mission ends honestly short of the rescue.
// Pure: given what the leader knows, it returns the tasks to publish.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/types/messages.hpp"

namespace swarm::brain {

/// Whether a task is over: delivered, or aborted (recalled or spent).
bool Finished(types::RescueStatus s);

struct RescueDispatchParams {
  double association_m = 15.0;         ///< reports this close are one survivor
  double collection_radius_m = 100.0;  ///< survivors a rescuer serves in one flight
  double exhausted_after_s = 2.0;      ///< unserved with no rescuer able this long: said
  /// Packs are swapped at the base (Scenario::battery_swap_s): a rescuer spent is not for good,
  /// it is able again on a fresh one (then idle on the ground).
  bool packs_swapped = false;
  bool IsValid(std::string* error) const;
};

/// One rescuer as the leader sees it.
struct RescuerView {
  types::AgentId id = types::kNoAgent;
  bool alive = false;  ///< alive or suspected (not failed, not lost)
  types::Mode mode = types::Mode::kFailed;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
};

struct DispatchInputs {
  const std::map<std::uint32_t, types::RescueTask>* tasks = nullptr;
  const std::map<std::uint64_t, types::Detection>* detections = nullptr;
  std::vector<RescuerView> rescuers;  ///< every rescuer of the scenario, in its order
  /// Whether a task's rescuer is gone: failed, or silent for the membership's lost_after_s.
  std::function<bool(types::AgentId)> gone;
  types::AgentId self = types::kNoAgent;
  std::uint32_t term = 0;
  double protocol_s = 0.0;
};

/// What to publish (each as dispatched), in this order: the reassigned tasks, then the new ones.
struct Dispatch {
  std::vector<types::RescueTask> reassigned;
  std::vector<types::RescueTask> dispatched;
  std::optional<std::size_t> exhausted;  ///< collections left unserved, said once
};

class RescueDispatcher {
 public:
  /// The flight level of a rescue from a rescuer's position to a collection's centre.
  using LevelFn = std::function<double(const Eigen::Vector2d&, const Eigen::Vector2d&)>;
  /// @throws std::invalid_argument if params are invalid.
  explicit RescueDispatcher(RescueDispatchParams params);
  Dispatch Step(const DispatchInputs& in, const LevelFn& level);

 private:
  struct Free {
    std::vector<types::AgentId> ids;
    std::vector<Eigen::Vector2d> where;
  };
  struct Untasked {
    std::vector<Eigen::Vector2d> points;
    std::vector<std::uint64_t> ids;
    std::vector<types::AgentId> stood_down;
  };
  Untasked FindUntasked(const DispatchInputs& in) const;
  bool Rearmed(const DispatchInputs& in, types::AgentId id) const;
  Free FreeRescuers(const DispatchInputs& in, const std::vector<types::AgentId>& stood_down) const;
  std::optional<std::size_t> CheckExhausted(const DispatchInputs& in,
                                            const std::map<std::uint32_t, types::RescueTask>& tasks,
                                            std::size_t untasked,
                                            const std::vector<types::AgentId>& stood_down);

  RescueDispatchParams params_;
  std::uint32_t task_counter_ = 0;
  std::optional<double> exhausted_since_p_;  // unserved reports, no rescuer able, since
  bool exhausted_said_ = false;
};

}  // namespace swarm::brain
