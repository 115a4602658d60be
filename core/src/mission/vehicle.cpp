// A simulated agent airframe in its scenario's world.
#include "swarm/mission/vehicle.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarm::mission {

SimulatedVehicle::SimulatedVehicle(const Scenario& scenario,
                                   const AgentSpec& agent,
                                   const physics::QuadrotorOptions& options)
    : terrain_(scenario.terrain),
      quad_(AirframeOf(agent), &terrain_, options),
      // Each agent meets its own turbulence, reproducibly: the seed mixes scenario and id.
      wind_(scenario.wind, scenario.seed * 1000003ULL + agent.id),
      role_(agent.role),
      pad_W_(agent.start_W.head<2>()),
      swap_s_(scenario.battery_swap_s) {
  quad_.Reset(agent.start_W, 0.0);
  // An agent that starts in the air starts hovering.
  if (!quad_.state().landed) quad_.TrimHover();
}

int SimulatedVehicle::AdvanceTo(double t_s, int max_steps) {
  const double dt = quad_.options().dt_s;
  const physics::ActiveFaults none;
  int steps = 0;
  while (quad_.state().time_s + dt <= t_s + 1e-12 && steps < max_steps) {
    Step({1000.0, 1000.0, 1000.0, 1000.0}, none);
    ++steps;
  }
  return steps;
}

void SimulatedVehicle::Step(const std::array<double, physics::kRotors>& pwm_us,
                            const physics::ActiveFaults& faults) {
  const auto& s = quad_.state();
  const double dt = quad_.options().dt_s;
  const double agl = s.body.p_W.z() - terrain_.Height(s.body.p_W.head<2>());
  const Eigen::Vector3d wind = wind_.Step(s.time_s, dt, std::max(0.0, agl), s.body.v_W);
  quad_.StepPwm(pwm_us, wind, faults);
  SwapPackOnItsPad();
}

// Landed on its pad with a spent pack, intact, for swap_s: the crew puts in a full one.
void SimulatedVehicle::SwapPackOnItsPad() {
  if (swap_s_ <= 0.0) return;
  const physics::QuadrotorState& s = quad_.state();
  const bool waiting = s.landed && !s.crashed &&
                       (s.body.p_W.head<2>() - pad_W_).norm() <= kOnItsPadM &&
                       s.battery.Soc(quad_.airframe().battery) < kSwapBelowSoc;
  if (!waiting) {
    waiting_since_s_.reset();
    return;
  }
  if (!waiting_since_s_) waiting_since_s_ = s.time_s;
  if (s.time_s - *waiting_since_s_ < swap_s_) return;
  quad_.mutable_state()->battery.discharged_ah = 0.0;
  waiting_since_s_.reset();
  ++packs_swapped_;
}

void SimulatedVehicle::FillState(types::AgentState* out) const {
  const physics::QuadrotorState& s = quad_.state();
  const physics::Airframe& a = quad_.airframe();
  out->role = role_;
  out->p_W = s.body.p_W;
  out->v_W = s.body.v_W;
  out->q_WB = s.body.q_WB;
  out->battery_soc = s.battery.Soc(a.battery);
  out->battery_voltage_v = physics::PackVoltage(a.battery, s.battery, s.battery.current_a);
  if (s.crashed) {
    out->mode = types::Mode::kFailed;
    out->health = 0.0;
  } else {
    out->mode = s.landed ? types::Mode::kIdle : types::Mode::kTransit;
    out->health = 1.0;
  }
}

}  // namespace swarm::mission
