// One simulated agent, advanced on mission time.
#include "swarm/sim/runner.hpp"

#include <algorithm>
#include <cmath>

#include "swarm/physics/battery.hpp"
#include "swarm/planning/sensor.hpp"

namespace swarm::sim {
namespace {

const mission::AgentSpec& SpecOf(const mission::Scenario& s, types::AgentId id) {
  const auto* spec = s.FindAgent(id);
  if (spec == nullptr) {
    throw std::invalid_argument("agent " + std::to_string(id) + " not in the scenario");
  }
  return *spec;
}

// Followers acknowledge the leader with the states they send anyway (each names its term and
// leader), not with a vote per heartbeat that every agent would hear: with N agents that was
// N^2 election messages per heartbeat period for the swarm. The leader then counts a follower
// heard within a few state periods.
brain::BrainParams WithStateAcks(const RunnerParams& p) {
  brain::BrainParams b = p.brain;
  b.election.ack_by_message = false;
  b.election.quorum_window_s = std::max(b.election.timeout_max_s, 3.5 * p.state_period_s);
  return b;
}

}  // namespace

AgentRunner::AgentRunner(const mission::Scenario& scenario,
                         types::AgentId id,
                         std::uint32_t incarnation,
                         const RunnerParams& params,
                         std::uint64_t seed)
    : params_(params),
      time_scale_(scenario.time_scale > 0.0 ? scenario.time_scale : 1.0),
      vehicle_(scenario, SpecOf(scenario, id), params.quadrotor),
      controller_(vehicle_.quadrotor().airframe(), params.controller),
      brain_(scenario, id, incarnation, WithStateAcks(params), seed),
      rng_(seed ^ 0x5eed5eedULL) {
  for (const auto& s : scenario.survivors) survivors_W_.push_back(s.p_W);
  next_control_s_ = vehicle_.time_s();
  next_look_s_ = vehicle_.time_s();
}

brain::VehicleView AgentRunner::View() const {
  const auto& s = vehicle_.quadrotor().state();
  brain::VehicleView v;
  v.p_W = s.body.p_W;
  v.v_W = s.body.v_W;
  v.battery_soc = s.battery.Soc(vehicle_.quadrotor().airframe().battery);
  v.health = s.crashed ? 0.0 : 1.0;
  v.landed = s.landed;
  v.crashed = s.crashed;
  return v;
}

void AgentRunner::Look(double t, brain::Outbox* out) {
  const auto& s = vehicle_.quadrotor().state();
  const auto& terrain = vehicle_.terrain();
  const double agl = s.body.p_W.z() - terrain.Height(s.body.p_W.head<2>());
  if (agl < params_.brain.min_look_agl_fraction * brain_.search_height_m()) return;
  // The camera is on a gimbal that keeps it pointing straight down: only the heading turns it.
  const Eigen::Vector3d x_B = s.body.q_WB * Eigen::Vector3d::UnitX();
  const Eigen::Quaterniond q_gimbal(
      Eigen::AngleAxisd(std::atan2(x_B.y(), x_B.x()), Eigen::Vector3d::UnitZ()));
  const planning::Polygon fp =
      planning::Footprint(params_.brain.camera, s.body.p_W, q_gimbal, terrain);
  const planning::DetectionRates rates = planning::RatesAtHeight(agl);
  const auto seen = planning::Look(fp, survivors_W_, rates, sensor_noise_, &rng_);
  brain_.OnLook(fp, seen, rates, t, out);
}

bool AgentRunner::AddFault(const types::FaultCommand& f) {
  if (f.kind == types::FaultKind::kMotor && f.index >= physics::kRotors) return false;
  for (const auto& w : windows_) {
    if (w.fault_id == f.fault_id) return true;  // already have it
  }
  windows_.push_back(f);
  return true;
}

namespace {
bool Active(const types::FaultCommand& f, double t) {
  return t >= f.start_mission_s && (f.duration_s <= 0.0 || t < f.start_mission_s + f.duration_s);
}
}  // namespace

bool AgentRunner::CommsMuted(double t) const {
  for (const auto& w : windows_) {
    if (w.kind == types::FaultKind::kCommsMute && Active(w, t)) return true;
  }
  return false;
}

physics::ActiveFaults AgentRunner::FaultsAt(double t, brain::Outbox* out) {
  physics::ActiveFaults f = faults_;
  for (const auto& w : windows_) {
    if (!Active(w, t)) continue;
    switch (w.kind) {
      case types::FaultKind::kMotor:
        f.thrust_scale[w.index] *= w.magnitude;
        break;
      case types::FaultKind::kBatteryDrain:
        f.battery_drain *= w.magnitude;
        break;
      case types::FaultKind::kSensorNoise:
        f.sensor_noise *= w.magnitude;
        break;
      case types::FaultKind::kCrash:
        brain_.Fail("fault " + std::to_string(w.fault_id) + ": crash", t, out);
        break;
      case types::FaultKind::kCommsMute:
        break;  // the edge's
    }
  }
  return f;
}

int AgentRunner::AdvanceTo(double t, brain::Outbox* out, int max_steps) {
  const double dt = vehicle_.quadrotor().options().dt_s;
  int steps = 0;
  // Fault windows are applied at this call's granularity (a loop period of the edge).
  const physics::ActiveFaults faults = windows_.empty() ? faults_ : FaultsAt(t, out);
  while (vehicle_.time_s() + dt <= t + 1e-9 && steps < max_steps) {
    const double now = vehicle_.time_s();
    if (now + 1e-9 >= next_control_s_) {
      const brain::VehicleView v = View();
      command_ = brain_.Control(v, now, params_.control_period_s, out);
      if (!command_.motors_off) {
        const auto& s = vehicle_.quadrotor().state();
        const auto& a = vehicle_.quadrotor().airframe();
        controller_.Update(s.body, command_.setpoint,
                           physics::PackVoltage(a.battery, s.battery, s.battery.current_a),
                           params_.control_period_s);
      } else {
        controller_.Reset();
      }
      next_control_s_ += params_.control_period_s;
    }
    if (now + 1e-9 >= next_look_s_) {
      sensor_noise_ = faults.sensor_noise;
      if (brain_.looking()) Look(now, out);
      next_look_s_ += params_.look_period_s;
    }
    static const std::array<double, physics::kRotors> kIdle = {1000.0, 1000.0, 1000.0, 1000.0};
    vehicle_.Step(command_.motors_off ? kIdle : controller_.output().pwm_us, faults);
    ++steps;
  }
  brain_.Tick(View(), t, out);
  return steps;
}

bool AgentRunner::StateDue(double t) const {
  const double p = t / time_scale_;
  if (p >= next_state_p_) return true;
  if (p < last_state_p_ + 0.25 * params_.state_period_s) return false;
  return brain_.mode() != said_mode_ || (brain_.onward_W() - said_onward_W_).norm() > 1.0;
}

types::AgentState AgentRunner::MakeState(double t) {
  const double p = t / time_scale_;
  if (p >= next_state_p_) {  // on time (an early one leaves the period's beat alone)
    next_state_p_ += params_.state_period_s;
    if (next_state_p_ <= p) next_state_p_ = p + params_.state_period_s;  // behind: no burst
  }
  types::AgentState s;
  vehicle_.FillState(&s);
  brain_.FillState(&s);
  s.seq = ++state_seq_;
  s.mission_time_s = t;
  last_state_p_ = p;
  said_onward_W_ = s.onward_v_W;
  said_mode_ = s.mode;
  return s;
}

types::AgentState AgentRunner::WaitingState() {
  types::AgentState s;
  vehicle_.FillState(&s);
  brain_.FillState(&s);
  s.seq = ++state_seq_;
  s.mission_time_s = 0.0;
  return s;
}

}  // namespace swarm::sim
