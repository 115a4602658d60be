// The quadrotor model: motors and battery advance first over the step, then the rigid body
// with RK4, the rotor speeds interpolated linearly across the step.
#include "swarm/physics/quadrotor.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::physics {

bool QuadrotorOptions::IsValid(std::string* error) const {
  if (!(dt_s > 0.0 && dt_s <= 0.02) || motor_substeps < 1) {
    if (error) *error = "physics step must be in (0, 20 ms] with at least one motor sub-step";
    return false;
  }
  return true;
}

Quadrotor::Quadrotor(const Airframe& airframe,
                     const Terrain* terrain,
                     const QuadrotorOptions& options)
    : airframe_(airframe), terrain_(terrain), options_(options) {}

double Quadrotor::GroundHeight() const {
  return terrain_ ? terrain_->Height(state_.body.p_W.head<2>()) : 0.0;
}

void Quadrotor::Reset(const Eigen::Vector3d& p_W, double yaw_rad) {
  state_ = QuadrotorState{};
  state_.body.p_W = p_W;
  state_.body.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  const double ground = GroundHeight();
  state_.landed = p_W.z() <= ground;
  if (state_.landed) state_.body.p_W.z() = ground;
}

double Quadrotor::HoverDuty() const {
  const double w = airframe_.HoverRotorSpeed();
  const double v_motor = VoltageForSpeed(airframe_.motor, airframe_.k_drag_nm_s2, w);
  const MotorState ss{w,
                      (v_motor - airframe_.motor.k_e_v_s_rad * w) / airframe_.motor.resistance_ohm};
  // The pack sags under the hover current, which itself depends on the duty: two fixed-point
  // passes converge to well below a microvolt for these resistances.
  double duty = 1.0;
  double current = kRotors * ss.current_a + airframe_.avionics_current_a;
  for (int k = 0; k < 3; ++k) {
    const double v_pack = PackVoltage(airframe_.battery, state_.battery, current);
    duty = v_pack > 0.0 ? std::min(1.0, v_motor / v_pack) : 1.0;
    current = kRotors * duty * ss.current_a + airframe_.avionics_current_a;
  }
  return duty;
}

void Quadrotor::TrimHover() {
  const double w = airframe_.HoverRotorSpeed();
  const double v_motor = VoltageForSpeed(airframe_.motor, airframe_.k_drag_nm_s2, w);
  for (auto& m : state_.motors) {
    m.speed_rad_s = w;
    m.current_a = (v_motor - airframe_.motor.k_e_v_s_rad * w) / airframe_.motor.resistance_ohm;
  }
}

void Quadrotor::StepPwm(const std::array<double, kRotors>& pwm_us,
                        const Eigen::Vector3d& wind_W,
                        const ActiveFaults& faults) {
  std::array<double, kRotors> w0{}, w1{};
  // The pack voltage seen during the step is the one under the last step's current.
  const double v_pack = PackVoltage(airframe_.battery, state_.battery, state_.battery.current_a);
  double current = airframe_.avionics_current_a;
  for (int i = 0; i < kRotors; ++i) {
    const double duty = DutyFromPwm(pwm_us[i]);
    w0[i] = state_.motors[i].speed_rad_s;
    const double i_motor =
        StepMotor(airframe_.motor, airframe_.k_drag_nm_s2 * faults.thrust_scale[i], duty * v_pack,
                  options_.dt_s, options_.motor_substeps, &state_.motors[i]);
    w1[i] = state_.motors[i].speed_rad_s;
    current += duty * i_motor;  // the ESC draws duty * motor current from the pack
  }
  Drain(airframe_.battery, current, options_.dt_s, faults.battery_drain, &state_.battery);
  Integrate(w0, w1, wind_W, faults);
}

void Quadrotor::StepRotorSpeeds(const std::array<double, kRotors>& speed_rad_s,
                                const Eigen::Vector3d& wind_W,
                                const ActiveFaults& faults) {
  std::array<double, kRotors> w0{};
  const double v_pack = PackVoltage(airframe_.battery, state_.battery, state_.battery.current_a);
  double current = airframe_.avionics_current_a;
  for (int i = 0; i < kRotors; ++i) {
    w0[i] = state_.motors[i].speed_rad_s;
    const double w = std::clamp(speed_rad_s[i], 0.0, airframe_.motor.max_speed_rad_s);
    const double k_drag = airframe_.k_drag_nm_s2 * faults.thrust_scale[i];
    const double v_motor = VoltageForSpeed(airframe_.motor, k_drag, w);
    state_.motors[i].speed_rad_s = w;
    state_.motors[i].current_a =
        std::max(0.0, (v_motor - airframe_.motor.k_e_v_s_rad * w) / airframe_.motor.resistance_ohm);
    current += (v_pack > 0.0 ? std::min(1.0, v_motor / v_pack) : 1.0) * state_.motors[i].current_a;
  }
  Drain(airframe_.battery, current, options_.dt_s, faults.battery_drain, &state_.battery);
  Integrate(w0, speed_rad_s, wind_W, faults);
}

void Quadrotor::Integrate(const std::array<double, kRotors>& w0,
                          const std::array<double, kRotors>& w1,
                          const Eigen::Vector3d& wind_W,
                          const ActiveFaults& faults) {
  const Airframe& a = airframe_;
  const double dt = options_.dt_s;
  const double k_t = a.k_thrust_n_s2;
  const double k_d = a.k_drag_nm_s2;
  const double J_r = a.motor.rotor_inertia_kgm2;
  const double half_rho_s_cd =
      0.5 * a.air_density_kg_m3 * a.body_drag_area_m2 * a.body_drag_coefficient;
  std::array<double, kRotors> dw{};
  for (int i = 0; i < kRotors; ++i) dw[i] = (w1[i] - w0[i]) / dt;
  const Eigen::Vector3d gravity(0.0, 0.0, -a.mass_kg * kGravity);
  Eigen::Vector4d thrust_at_end = Eigen::Vector4d::Zero();

  auto wrench = [&](double tau, const RigidBodyState& s) {
    double thrust = 0.0, h_rotors = 0.0;
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    for (int i = 0; i < kRotors; ++i) {
      const double w = w0[i] + dw[i] * tau;
      const double f = faults.thrust_scale[i] * k_t * w * w;
      thrust += f;
      torque.x() += a.arm_m * kArmDir[i][1] * f;  // y_i F_i
      torque.y() -= a.arm_m * kArmDir[i][0] * f;  // -x_i F_i
      // Aerodynamic reaction (eq. 2.11) and the reaction to spinning the rotor up (J_r w').
      torque.z() -= kSpin[i] * (faults.thrust_scale[i] * k_d * w * w + J_r * dw[i]);
      h_rotors += kSpin[i] * J_r * w;
      if (tau == dt) thrust_at_end(i) = f;
    }
    // Gyroscopic moment of the rotors (eq. 2.13): -w_B x (0, 0, sum s_i J_r w_i).
    torque -= s.w_B.cross(Eigen::Vector3d(0.0, 0.0, h_rotors));
    Wrench u;
    const Eigen::Vector3d v_air = s.v_W - wind_W;
    u.f_W = s.q_WB * Eigen::Vector3d(0.0, 0.0, thrust) + gravity -
            half_rho_s_cd * v_air.norm() * v_air;  // body drag (eq. 2.8)
    u.tau_B = torque;
    return u;
  };
  const Eigen::Vector2d xy_before = state_.body.p_W.head<2>();
  StepRk4(a.mass_kg, a.inertia_kgm2, dt, wrench, &state_.body);
  state_.time_s += dt;
  state_.wind_W = wind_W;
  state_.rotor_thrust_n = thrust_at_end;
  Contact(xy_before);
}

void Quadrotor::Contact(const Eigen::Vector2d& xy_before) {
  RigidBodyState& b = state_.body;
  if (state_.landed) {
    // Resting at the start of the step: it stays put (friction) unless the thrust lifted it.
    const double ground = terrain_ ? terrain_->Height(xy_before) : 0.0;
    if (b.p_W.z() <= ground) {
      b.p_W.head<2>() = xy_before;
      Rest(ground);
      return;
    }
    state_.landed = false;
    return;
  }
  const double ground = GroundHeight();
  if (b.p_W.z() > ground) return;
  // Touchdown: record how hard, and whether it was a landing or a crash.
  state_.touchdown_speed_m_s = b.v_W.norm();
  const Eigen::Vector3d up_B = b.q_WB * Eigen::Vector3d::UnitZ();
  const double tilt = std::acos(std::clamp(up_B.z(), -1.0, 1.0));
  if (state_.touchdown_speed_m_s > airframe_.safe_touchdown_speed_m_s ||
      tilt > options_.max_landing_tilt_rad) {
    state_.crashed = true;
  }
  state_.landed = true;
  Rest(ground);
}

void Quadrotor::Rest(double ground_m) {
  // On the ground: no penetration, no motion, level with the yaw kept.
  RigidBodyState& b = state_.body;
  b.p_W.z() = ground_m;
  b.v_W.setZero();
  b.w_B.setZero();
  const Eigen::Vector3d fwd = b.q_WB * Eigen::Vector3d::UnitX();
  b.q_WB =
      Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(fwd.y(), fwd.x()), Eigen::Vector3d::UnitZ()));
}

}  // namespace swarm::physics
