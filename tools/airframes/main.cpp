// swarm_airframes: the derived figures of every airframe (hover speed, duty, current, power,
// thrust-to-weight, motor time constant, hover endurance to empty), as a Markdown table.
#include <algorithm>
#include <cstdio>

#include "swarm/physics/quadrotor.hpp"

namespace {

using namespace swarm::physics;

// Holds 5 m with a height PD on the ESC duty until the pack can no longer keep it up.
double HoverEndurance(const Airframe& a) {
  Quadrotor q(a, nullptr, QuadrotorOptions{});
  q.Reset(Eigen::Vector3d(0, 0, 5), 0.0);
  q.TrimHover();
  const ActiveFaults none;
  while (q.state().time_s < 7200.0) {
    const auto& b = q.state().body;
    const double err = 5.0 - b.p_W.z();
    const double duty = std::clamp(q.HoverDuty() + 0.08 * err - 0.05 * b.v_W.z(), 0.0, 1.0);
    const double pwm = PwmFromDuty(duty);
    q.StepPwm({pwm, pwm, pwm, pwm}, Eigen::Vector3d::Zero(), none);
    if (err > 0.5 && duty >= 1.0) break;
  }
  return q.state().time_s;
}

}  // namespace

int main() {
  std::printf(
      "| airframe | mass kg | hover rotor speed rad/s | hover duty (full pack) | "
      "hover current A | hover power W | thrust/weight | motor time constant ms | "
      "hover to empty s |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const Airframe& a : AllAirframes()) {
    Quadrotor q(a, nullptr, QuadrotorOptions{});
    q.Reset(Eigen::Vector3d(0, 0, 5), 0.0);
    q.TrimHover();
    const double w = a.HoverRotorSpeed();
    const double duty = q.HoverDuty();
    const double i_motor = q.state().motors[0].current_a;
    const double current = kRotors * duty * i_motor + a.avionics_current_a;
    const double power = current * PackVoltage(a.battery, {}, current);
    const double tau_ms = 1e3 * SpeedTimeConstant(a.motor, a.k_drag_nm_s2, w);
    std::printf("| %s | %.2f | %.0f | %.3f | %.2f | %.0f | %.2f | %.1f | %.0f |\n", a.name.c_str(),
                a.mass_kg, w, duty, current, power, a.ThrustToWeight(), tau_ms, HoverEndurance(a));
  }
  return 0;
}
