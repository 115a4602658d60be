// Brushless motor dynamics behind a one-quadrant ESC.
#include "swarm/physics/motor.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::physics {

bool MotorParams::IsValid(std::string* error) const {
  const bool ok = resistance_ohm > 0.0 && inductance_h > 0.0 && k_e_v_s_rad > 0.0 &&
                  k_t_nm_a > 0.0 && friction_nm_s_rad >= 0.0 && rotor_inertia_kgm2 > 0.0 &&
                  max_current_a > 0.0 && max_speed_rad_s > 0.0;
  if (!ok && error) *error = "motor constants must be positive (friction non-negative)";
  return ok;
}

double StepMotor(const MotorParams& m,
                 double k_drag,
                 double voltage_v,
                 double dt_s,
                 int substeps,
                 MotorState* s) {
  const double h = dt_s / substeps;
  const double h_over_l = h / m.inductance_h;
  const double inv_denominator = 1.0 / (1.0 + h_over_l * m.resistance_ohm);
  const double h_over_j = h / m.rotor_inertia_kgm2;
  double charge = 0.0;
  for (int k = 0; k < substeps; ++k) {
    const double w = s->speed_rad_s;
    // Implicit in i: i' = (i + h/L (V - k_e w)) / (1 + h R / L).
    const double i =
        std::clamp((s->current_a + h_over_l * (voltage_v - m.k_e_v_s_rad * w)) * inv_denominator,
                   0.0, m.max_current_a);
    const double torque = m.k_t_nm_a * i - m.friction_nm_s_rad * w - k_drag * w * w;
    s->speed_rad_s = std::clamp(w + h_over_j * torque, 0.0, m.max_speed_rad_s);
    s->current_a = i;
    charge += i;
  }
  return charge / substeps;
}

MotorState SteadyState(const MotorParams& m, double k_drag, double voltage_v) {
  // k_D w^2 + (k_f + k_t k_e / R) w - k_t V / R = 0, positive root.
  const double b = m.friction_nm_s_rad + m.k_t_nm_a * m.k_e_v_s_rad / m.resistance_ohm;
  const double c = -m.k_t_nm_a * std::max(0.0, voltage_v) / m.resistance_ohm;
  double w = k_drag > 0.0 ? (-b + std::sqrt(b * b - 4.0 * k_drag * c)) / (2.0 * k_drag) : -c / b;
  w = std::min(w, m.max_speed_rad_s);
  MotorState s;
  s.speed_rad_s = w;
  s.current_a =
      std::clamp((voltage_v - m.k_e_v_s_rad * w) / m.resistance_ohm, 0.0, m.max_current_a);
  return s;
}

double VoltageForSpeed(const MotorParams& m, double k_drag, double w) {
  const double i = (m.friction_nm_s_rad * w + k_drag * w * w) / m.k_t_nm_a;
  return m.resistance_ohm * i + m.k_e_v_s_rad * w;
}

double SpeedTimeConstant(const MotorParams& m, double k_drag, double w0) {
  return m.rotor_inertia_kgm2 /
         (m.k_t_nm_a * m.k_e_v_s_rad / m.resistance_ohm + m.friction_nm_s_rad + 2.0 * k_drag * w0);
}

}  // namespace swarm::physics
