// One simulated agent: its brain, flight controller, camera and airframe in the scenario's
// world, advanced together to a mission time. Physics runs at 1 kHz, control at 200 Hz and the
// camera every look period (all mission time); the caller feeds the brain what the agent hears
// and sends what it says. The agent process and the mission simulation both use it.
#pragma once

#include <climits>
#include <cstdint>
#include <memory>
#include <random>

#include "swarm/brain/brain.hpp"
#include "swarm/control/controller.hpp"
#include "swarm/mission/vehicle.hpp"

namespace swarm::sim {

struct RunnerParams {
  double control_period_s = 0.005;  ///< mission s (200 Hz)
  double look_period_s = 0.5;       ///< mission s between camera looks
  double state_period_s = 0.1;      ///< protocol s between state messages
  brain::BrainParams brain;
  physics::QuadrotorOptions quadrotor;
  control::ControllerParams controller;
};

class AgentRunner {
 public:
  /// @throws std::invalid_argument for an agent or airframe the scenario does not have.
  AgentRunner(const mission::Scenario& scenario,
              types::AgentId id,
              std::uint32_t incarnation,
              const RunnerParams& params,
              std::uint64_t seed);

  /// Physics, control and camera up to mission time t (at most max_steps physics steps, so a
  /// slow machine lags rather than stalls), then the brain's protocol tick.
  /// @returns the physics steps taken.
  int AdvanceTo(double t, brain::Outbox* out, int max_steps = INT_MAX);

  /// An operator command, answered by the brain with the vehicle as it is now.
  brain::CommandReply OnCommand(const types::MissionCommand& c, double t, brain::Outbox* out) {
    return brain_.OnCommand(c, View(), t, out);
  }
  /// Before the mission starts (a start command sets the clock): the time scale it gives.
  void SetTimeScale(double scale) {
    time_scale_ = scale;
    brain_.SetTimeScale(scale);
  }
  /// The state as it stands, stamped mission time 0, for the heartbeat of an agent waiting for
  /// the start command (the state timer is left alone).
  types::AgentState WaitingState();
  /// True when a state message is due at mission time t; MakeState then stamps it. Due when its
  /// period is up, and early (no sooner than a quarter period after the last) when the mode or
  /// the way on changed by more than 1 m/s since the last: peers plan on what states say, and
  /// with states seconds apart (a time scale, a large swarm) a hover setting off, a leg's end
  /// or a climb begun would go unsaid that long (a searcher climbing in place at the end of its
  /// sweep was heard still sweeping away from one hovering 4 m from it: fuzz seed 2119, 4.4 m).
  bool StateDue(double t) const;
  types::AgentState MakeState(double t);

  brain::Brain& brain() { return brain_; }
  const brain::Brain& brain() const { return brain_; }
  const mission::SimulatedVehicle& vehicle() const { return vehicle_; }
  brain::VehicleView View() const;
  double time_s() const { return vehicle_.time_s(); }
  /// The sequence number of the last state made (0 before the first).
  std::uint32_t state_seq() const { return state_seq_; }
  /// Physics faults applied from now on (motor, battery, sensor); identity by default.
  void SetFaults(const physics::ActiveFaults& faults) { faults_ = faults; }

  /// A fault (from swarm/fault or a campaign), active from start_mission_s for duration_s
  /// (until the end if <= 0): motor `index` (0-3, the airframe's rotor order) thrust scaled by
  /// `magnitude` (0 cuts it); battery drain or camera noise multiplied by `magnitude`; crash:
  /// the agent fails at once and says so. Comms mute is for the edge to honour (CommsMuted).
  /// A repeated fault_id is ignored. @returns false (and changes nothing) for a motor index
  /// the airframe does not have.
  bool AddFault(const types::FaultCommand& fault);
  /// True while a comms-mute fault is active at mission time t.
  bool CommsMuted(double t) const;

 private:
  void Look(double t, brain::Outbox* out);
  physics::ActiveFaults FaultsAt(double t, brain::Outbox* out);

  RunnerParams params_;
  double time_scale_;
  mission::SimulatedVehicle vehicle_;
  control::FlightController controller_;
  brain::Brain brain_;
  std::vector<Eigen::Vector2d> survivors_W_;  // the simulated world's truth, for the camera
  std::mt19937_64 rng_;
  physics::ActiveFaults faults_;              // set directly (SetFaults)
  std::vector<types::FaultCommand> windows_;  // added as faults (AddFault)
  double sensor_noise_ = 1.0;
  brain::Command command_;
  double next_control_s_ = 0.0;
  double next_look_s_ = 0.0;
  double next_state_p_ = -1e9;
  double last_state_p_ = -1e9;
  Eigen::Vector3d said_onward_W_ = Eigen::Vector3d::Zero();  // as the last state said
  types::Mode said_mode_ = types::Mode::kIdle;
  std::uint32_t state_seq_ = 0;
};

}  // namespace swarm::sim
