// One agent's simulated airframe in its scenario's world: the quadrotor model over the
// scenario's terrain, in the scenario's wind, stepped to whatever mission time the caller asks.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "swarm/mission/scenario.hpp"
#include "swarm/physics/faults.hpp"
#include "swarm/physics/quadrotor.hpp"
#include "swarm/physics/wind.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::mission {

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

 private:
  physics::Terrain terrain_;
  physics::Quadrotor quad_;
  physics::WindModel wind_;
  types::Role role_;
};

}  // namespace swarm::mission
