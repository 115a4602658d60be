// Brushless DC motor with propeller (thesis eq. 2.53-2.58) behind an ESC:
//   L di/dt = V_m - R i - k_e w,     J dw/dt = k_t i - k_f w - k_D w^2,
// with V_m = duty * V_pack. The propeller's drag torque k_D w^2 is the load T_L.
#pragma once

#include <string>

namespace swarm::physics {

struct MotorParams {
  double resistance_ohm = 0.1;       ///< winding R_w
  double inductance_h = 2e-5;        ///< winding L_w
  double k_e_v_s_rad = 0.004;        ///< back-EMF constant (SI: k_t = k_e)
  double k_t_nm_a = 0.004;           ///< torque constant
  double friction_nm_s_rad = 1e-7;   ///< viscous friction k_f
  double rotor_inertia_kgm2 = 2e-6;  ///< rotor and propeller J_r
  double max_current_a = 20.0;       ///< ESC current limit
  double max_speed_rad_s = 3000.0;   ///< mechanical limit

  bool IsValid(std::string* error) const;
};

struct MotorState {
  double speed_rad_s = 0.0;
  double current_a = 0.0;
};

/// Advances one motor by dt with `substeps` semi-implicit Euler steps: the current (electrical
/// time constant L/R, a fraction of a millisecond) implicitly, so any step is stable; the speed
/// (mechanical time constant, tens of ms) explicitly. The ESC conducts one way only (no
/// regenerative braking): current and speed stay non-negative, current below max_current_a.
/// @param k_drag_nm_s2 propeller drag coefficient k_D (scaled by any propeller fault)
/// @returns the mean current drawn from the motor over the step
double StepMotor(const MotorParams& m,
                 double k_drag_nm_s2,
                 double voltage_v,
                 double dt_s,
                 int substeps,
                 MotorState* s);

/// Steady state at a given motor voltage (solves k_t (V - k_e w)/R = k_f w + k_D w^2).
MotorState SteadyState(const MotorParams& m, double k_drag_nm_s2, double voltage_v);

/// Motor voltage that holds `speed_rad_s` in steady state.
double VoltageForSpeed(const MotorParams& m, double k_drag_nm_s2, double speed_rad_s);

/// Time constant of small speed changes around `speed_rad_s` (the linearised mechanical pole;
/// the electrical one is much faster): J / (k_t k_e / R + k_f + 2 k_D w0).
double SpeedTimeConstant(const MotorParams& m, double k_drag_nm_s2, double speed_rad_s);

}  // namespace swarm::physics
