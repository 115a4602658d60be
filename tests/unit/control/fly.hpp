// Closed-loop flights for control tests: the full quadrotor model (ESCs, motors, battery) at
// 1 kHz with the flight controller at a chosen rate.
#pragma once

#include <cmath>
#include <functional>

#include "swarm/control/controller.hpp"
#include "swarm/physics/quadrotor.hpp"

namespace swarm::control::testing {

struct Flight {
  double max_error_m = 0.0;  ///< largest position error after `measure_from_s`
  double iae_m_s = 0.0;      ///< integral of |position error| after `measure_from_s`
  bool ok = true;            ///< the controller always had an output
};

/// Flies `seconds` from the quadrotor's present state, following setpoint(t).
inline Flight Fly(physics::Quadrotor* quad,
                  FlightController* controller,
                  double rate_hz,
                  double seconds,
                  const std::function<FlatOutput(double)>& setpoint,
                  double measure_from_s = 0.0,
                  const std::function<bool(const physics::QuadrotorState&)>& stop = nullptr) {
  Flight f;
  const double dt = quad->options().dt_s;
  const int every = std::max(1, static_cast<int>(std::lround(1.0 / (rate_hz * dt))));
  const double t0 = quad->state().time_s;
  const physics::ActiveFaults none;
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int k = 0; k < steps; ++k) {
    const physics::QuadrotorState& s = quad->state();
    const double t = s.time_s - t0;
    const FlatOutput sp = setpoint(t);
    if (k % every == 0) {
      const double v =
          physics::PackVoltage(quad->airframe().battery, s.battery, s.battery.current_a);
      f.ok = controller->Update(s.body, sp, v, every * dt) && f.ok;
    }
    quad->StepPwm(controller->output().pwm_us, Eigen::Vector3d::Zero(), none);
    if (t >= measure_from_s) {
      const double e = (quad->state().body.p_W - sp.p_W).norm();
      f.max_error_m = std::max(f.max_error_m, e);
      f.iae_m_s += e * dt;
    }
    if (stop && stop(quad->state())) break;
  }
  return f;
}

inline FlatOutput Hold(const Eigen::Vector3d& p, double yaw = 0.0) {
  FlatOutput y;
  y.p_W = p;
  y.yaw_rad = yaw;
  return y;
}

}  // namespace swarm::control::testing
