// Airframes, the X mixer and the ESC pulse-width model.
#include "swarm/physics/airframe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace swarm::physics {

bool Airframe::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = name + ": " + why;
    return false;
  };
  if (!(mass_kg > 0.0)) return fail("mass must be positive");
  if (!(inertia_kgm2.minCoeff() > 0.0)) return fail("inertia must be positive");
  if (!(arm_m > 0.0) || !(k_thrust_n_s2 > 0.0) || !(k_drag_nm_s2 > 0.0)) {
    return fail("arm length, k_T and k_D must be positive");
  }
  if (body_drag_area_m2 < 0.0 || body_drag_coefficient < 0.0 || !(air_density_kg_m3 > 0.0)) {
    return fail("drag area, drag coefficient and air density must be non-negative");
  }
  if (!motor.IsValid(error) || !battery.IsValid(error)) return false;
  if (ThrustToWeight() < 1.2) return fail("cannot lift itself with margin (thrust/weight < 1.2)");
  return true;
}

double Airframe::HoverRotorSpeed() const {
  return std::sqrt(mass_kg * kGravity / (kRotors * k_thrust_n_s2));
}

double Airframe::ThrustToWeight() const {
  const double full_voltage = battery.cells * 4.2;
  const MotorState s = SteadyState(motor, k_drag_nm_s2, full_voltage);
  return kRotors * k_thrust_n_s2 * s.speed_rad_s * s.speed_rad_s / (mass_kg * kGravity);
}

double MaxLevelAirspeed(const Airframe& a, double tilt_rad) {
  const double drag = 0.5 * a.air_density_kg_m3 * a.body_drag_coefficient * a.body_drag_area_m2;
  if (!(drag > 0.0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(a.mass_kg * kGravity * std::tan(tilt_rad) / drag);
}

double FlyableWind(const Airframe& a) { return kFlyableWindFraction * MaxLevelAirspeed(a); }

double SocFloorForThrust(const Airframe& a, double thrust_to_weight) {
  if (a.battery.ideal) return 0.0;
  const double speed = std::sqrt(std::max(thrust_to_weight, 0.0)) * a.HoverRotorSpeed();
  const double volts = VoltageForSpeed(a.motor, a.k_drag_nm_s2, speed);
  const double amps =
      kRotors * SteadyState(a.motor, a.k_drag_nm_s2, volts).current_a + a.avionics_current_a;
  const double open_circuit = volts + a.battery.internal_resistance_ohm * amps;
  // The cell voltage falls as the charge does: bisect for where it meets what is needed.
  double lo = 0.0, hi = 1.0;  // state of charge
  if (a.battery.cells * CellVoltage(0.0) < open_circuit) return 1.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (a.battery.cells * CellVoltage(1.0 - mid) >= open_circuit ? hi : lo) = mid;
  }
  return hi;
}

double HoverEnduranceS(const Airframe& a) {
  if (a.battery.ideal) return std::numeric_limits<double>::infinity();
  const double volts = VoltageForSpeed(a.motor, a.k_drag_nm_s2, a.HoverRotorSpeed());
  const double motor_amps = kRotors * SteadyState(a.motor, a.k_drag_nm_s2, volts).current_a;
  // The ESCs convert at the pack's nominal voltage: the pack gives motor power / pack volts.
  const double pack_v = a.battery.cells * 3.7;
  const double amps = motor_amps * volts / pack_v + a.avionics_current_a;
  return (1.0 - SocFloorForThrust(a, 1.0)) * a.battery.capacity_ah * 3600.0 / amps;
}

Airframe ThesisAirframe() {
  Airframe a;
  a.name = "thesis";
  a.mass_kg = 0.26;
  a.inertia_kgm2 = {0.00065, 0.00065, 0.0014};
  a.arm_m = 0.125;
  constexpr double kSpeedScale = 60.0;  // normalised rotor speed = w / 60
  a.k_thrust_n_s2 = 0.001 / (kSpeedScale * kSpeedScale);
  a.k_drag_nm_s2 = 0.00002 / (kSpeedScale * kSpeedScale);
  a.body_drag_area_m2 = 0.01;
  a.body_drag_coefficient = 1.0;
  a.avionics_current_a = 0.3;
  a.motor.resistance_ohm = 0.12;
  a.motor.inductance_h = 2.0e-5;
  a.motor.k_e_v_s_rad = 60.0 / (2.0 * M_PI * 2300.0);  // 2300 KV
  a.motor.k_t_nm_a = a.motor.k_e_v_s_rad;
  a.motor.friction_nm_s_rad = 2.0e-7;
  a.motor.rotor_inertia_kgm2 = 2.5e-6;  // 5-inch propeller and bell
  a.motor.max_current_a = 25.0;
  a.motor.max_speed_rad_s = 3500.0;
  a.battery.cells = 3;
  a.battery.capacity_ah = 2.51;  // calibrated: see BatteryTest.ThesisAirframeHoversAbout1020s
  a.battery.internal_resistance_ohm = 0.03;
  return a;
}

Airframe Sar15Airframe() {
  Airframe a;
  a.name = "sar_1_5kg";
  a.mass_kg = 1.5;
  a.inertia_kgm2 = {0.0156, 0.0156, 0.0289};
  a.arm_m = 0.225;
  a.k_thrust_n_s2 = 1.34e-5;  // 10x4.5 propeller: 3.7 N at 524 rad/s (5000 rpm)
  a.k_drag_nm_s2 = 2.5e-7;
  a.body_drag_area_m2 = 0.04;
  a.body_drag_coefficient = 1.1;
  a.avionics_current_a = 0.8;  // flight computer, radio, camera gimbal
  a.motor.resistance_ohm = 0.18;
  a.motor.inductance_h = 4.0e-5;
  a.motor.k_e_v_s_rad = 60.0 / (2.0 * M_PI * 920.0);  // 920 KV
  a.motor.k_t_nm_a = a.motor.k_e_v_s_rad;
  a.motor.friction_nm_s_rad = 5.0e-6;
  a.motor.rotor_inertia_kgm2 = 2.0e-5;
  a.motor.max_current_a = 30.0;
  a.motor.max_speed_rad_s = 1500.0;
  a.battery.cells = 4;
  a.battery.capacity_ah = 5.2;
  a.battery.internal_resistance_ohm = 0.02;
  return a;
}

const std::vector<Airframe>& AllAirframes() {
  static const std::vector<Airframe> kAll = {ThesisAirframe(), Sar15Airframe()};
  return kAll;
}

bool AirframeByName(const std::string& name, Airframe* out) {
  for (const Airframe& a : AllAirframes()) {
    if (a.name == name) {
      *out = a;
      return true;
    }
  }
  return false;
}

Mixer::Mixer(const Airframe& a) {
  const double c = a.k_drag_nm_s2 / a.k_thrust_n_s2;
  for (int i = 0; i < kRotors; ++i) {
    const double x = a.arm_m * kArmDir[i][0];
    const double y = a.arm_m * kArmDir[i][1];
    A_(0, i) = 1.0;
    A_(1, i) = y;   // tau_x = sum of y_i F_i
    A_(2, i) = -x;  // tau_y = -sum of x_i F_i
    A_(3, i) = -kSpin[i] * c;
  }
  A_inv_ = A_.inverse();
}

Eigen::Vector4d Mixer::Allocate(const Eigen::Vector4d& wrench, double max_thrust_n) const {
  return (A_inv_ * wrench).cwiseMax(0.0).cwiseMin(max_thrust_n);
}

std::array<double, kRotors> PwmFromCommands(double throttle,
                                            double roll,
                                            double pitch,
                                            double yaw) {
  const double f = std::clamp(throttle, 0.0, 1.0);
  const double u[3] = {std::clamp(roll, -1.0, 1.0), std::clamp(pitch, -1.0, 1.0),
                       std::clamp(yaw, -1.0, 1.0)};
  // Signs of each rotor's share of roll, pitch and yaw torque in the X layout (mixer rows).
  constexpr double kSign[kRotors][3] = {{-1, -1, -1}, {+1, +1, -1}, {+1, -1, +1}, {-1, +1, +1}};
  std::array<double, kRotors> pwm{};
  for (int i = 0; i < kRotors; ++i) {
    const double mix = kSign[i][0] * u[0] + kSign[i][1] * u[1] + kSign[i][2] * u[2];
    pwm[i] = std::clamp((mix * f / 2.0 + f) * 1000.0 + 1000.0, 1000.0, 2000.0);
  }
  return pwm;
}

double DutyFromPwm(double pwm_us) { return std::clamp((pwm_us - 1000.0) / 1000.0, 0.0, 1.0); }
double PwmFromDuty(double duty) { return 1000.0 + 1000.0 * std::clamp(duty, 0.0, 1.0); }

}  // namespace swarm::physics
