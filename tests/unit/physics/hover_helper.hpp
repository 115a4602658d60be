// A minimal altitude hold for physics tests: hover duty feedforward plus a PD on height,
// identical on all four ESCs (a symmetric airframe needs no attitude control to hover level).
#pragma once

#include <algorithm>

#include "swarm/physics/quadrotor.hpp"

namespace swarm::physics::testing {

/// Runs until the vehicle can no longer hold `height_m` (duty saturated and sinking 0.5 m
/// below it) or `max_s` passes; returns the time it held.
inline double HoverUntilEmpty(Quadrotor* quad, double height_m, double max_s) {
  const double dt = quad->options().dt_s;
  const ActiveFaults none;
  while (quad->state().time_s < max_s) {
    const auto& b = quad->state().body;
    const double err = height_m - b.p_W.z();
    const double duty = std::clamp(quad->HoverDuty() + 0.08 * err - 0.05 * b.v_W.z(), 0.0, 1.0);
    const double pwm = PwmFromDuty(duty);
    quad->StepPwm({pwm, pwm, pwm, pwm}, Eigen::Vector3d::Zero(), none);
    if (err > 0.5 && duty >= 1.0) break;
    (void)dt;
  }
  return quad->state().time_s;
}

}  // namespace swarm::physics::testing
