// One agent's simulated airframe in its scenario's world: the quadrotor model over the
// scenario's terrain, in the scenario's wind, stepped to whatever mission time the caller asks,
// and its pack swapped by the base's ground crew where the scenario has one.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "swarm/mission/scenario.hpp"
#include "swarm/physics/faults.hpp"
#include "swarm/physics/quadrotor.hpp"
#include "swarm/physics/wind.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::mission {

/// The ground crew swaps a pack with less than this left (Scenario::battery_swap_s)...
inline constexpr double kSwapBelowSoc = 0.9;
/// ...of an agent landed within this of its start, the base's pad it takes off from.
inline constexpr double kOnItsPadM = 5.0;

class SimulatedVehicle {
 public:
  /// @throws std::invalid_argument if the agent's airframe is unknown or invalid.
  SimulatedVehicle(const Scenario& scenario,
                   const AgentSpec& agent,
                   const physics::QuadrotorOptions& options = {});

  /// Steps the physics (ESCs at idle until a controller drives them) until mission time t_s,
  /// at most max_steps steps. Returns the steps taken.
  int AdvanceTo(double t_s, int max_steps);

  /// One physics step with the ESCs driven at `pwm_us`, in the scenario's wind.
  void Step(const std::array<double, physics::kRotors>& pwm_us,
            const physics::ActiveFaults& faults);

  /// The agent's state as published: pose, velocity, battery from the model, mode.
  void FillState(types::AgentState* out) const;

  const physics::Quadrotor& quadrotor() const { return quad_; }
  const physics::Terrain& terrain() const { return terrain_; }
  double time_s() const { return quad_.state().time_s; }
  /// Packs the ground crew has swapped.
  int packs_swapped() const { return packs_swapped_; }

 private:
  void SwapPackOnItsPad();

  physics::Terrain terrain_;
  physics::Quadrotor quad_;
  physics::WindModel wind_;
  types::Role role_;
  Eigen::Vector2d pad_W_;
  double swap_s_;
  std::optional<double> waiting_since_s_;  ///< on its pad with a spent pack since
  int packs_swapped_ = 0;
};

}  // namespace swarm::mission
