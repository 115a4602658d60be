// Airframe parameters and the X-frame motor layout used everywhere.
//
// Body frame B is FLU (x forward, y left, z up). Motors, X layout, seen from above:
//
//        front
//     M3 (CW)   M1 (CCW)        index 0 = M1 front-right, spins CCW (+z_B)
//          \   /                index 1 = M2 rear-left,   spins CCW (+z_B)
//            X                  index 2 = M3 front-left,  spins CW  (-z_B)
//          /   \                index 3 = M4 rear-right,  spins CW  (-z_B)
//     M2 (CCW)  M4 (CW)
//
// Each rotor pushes +z_B with F = k_T w^2 and twists the body by -s k_D w^2 about z_B
// (s = +1 for CCW), so the CCW pair yaws the body clockwise.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/physics/battery.hpp"
#include "swarm/physics/motor.hpp"

namespace swarm::physics {

constexpr int kRotors = 4;
constexpr double kGravity = 9.80665;  ///< m/s^2
/// Spin direction of each rotor about +z_B: +1 CCW, -1 CW.
constexpr std::array<double, kRotors> kSpin = {+1.0, +1.0, -1.0, -1.0};
/// Unit direction of each arm in the body x-y plane (times arm length gives the rotor position).
constexpr double kInvSqrt2 = 0.70710678118654752;
constexpr std::array<std::array<double, 2>, kRotors> kArmDir = {{{kInvSqrt2, -kInvSqrt2},
                                                                 {-kInvSqrt2, kInvSqrt2},
                                                                 {kInvSqrt2, kInvSqrt2},
                                                                 {-kInvSqrt2, -kInvSqrt2}}};

struct Airframe {
  std::string name;
  double mass_kg = 1.0;
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d::Ones();  ///< principal moments (Ixx, Iyy, Izz)
  double arm_m = 0.2;                                      ///< centre to rotor axis
  double k_thrust_n_s2 = 1e-5;                             ///< F = k_T w^2, N/(rad/s)^2
  double k_drag_nm_s2 = 1e-7;          ///< rotor drag torque k_D w^2, N m/(rad/s)^2
  double body_drag_area_m2 = 0.02;     ///< S_w of eq. 2.8
  double body_drag_coefficient = 1.0;  ///< c_D of eq. 2.8
  double air_density_kg_m3 = 1.225;
  double avionics_current_a = 0.5;        ///< flight computer, radios, sensors
  double safe_touchdown_speed_m_s = 1.0;  ///< faster is a crash
  MotorParams motor;
  BatteryParams battery;

  bool IsValid(std::string* error) const;
  /// Rotor speed at which the four rotors carry the weight.
  double HoverRotorSpeed() const;
  /// Thrust-to-weight ratio at the motors' speed limit.
  double ThrustToWeight() const;
};

/// The tilt within which the flight controller holds the thrust direction (the default of
/// control::ControllerParams::max_tilt_rad): the flight envelope's tilt.
constexpr double kEnvelopeTiltRad = 0.6;
/// The strongest mean wind an airframe is flown in, as a fraction of its top level airspeed:
/// into such a wind it still makes a quarter of that speed toward home, and its position loop
/// keeps some tilt to correct with.
constexpr double kFlyableWindFraction = 0.75;

/// Highest steady level airspeed, m/s: the body drag (eq. 2.8) balancing the horizontal thrust
/// of a vehicle tilted `tilt_rad` that carries its weight.
double MaxLevelAirspeed(const Airframe& a, double tilt_rad = kEnvelopeTiltRad);
/// The strongest mean wind it is flown in: kFlyableWindFraction of MaxLevelAirspeed.
double FlyableWind(const Airframe& a);

/// The state of charge below which the pack, sagging under the hover current, no longer lets
/// the motors give `thrust_to_weight` (1 is a bare hover): under it the vehicle cannot brake a
/// descent, and then cannot hold itself up. The cell voltage curve of thesis algorithm 2.1
/// falls steeply under 20 % charge, so this is well above the 5 % a flat curve would suggest.
double SocFloorForThrust(const Airframe& a, double thrust_to_weight);

/// How long a hover lasts on a full pack, s, estimated from the hover current at the pack's
/// nominal voltage (3.7 V a cell) down to SocFloorForThrust(1.0): 5-6 % above the simulated
/// hover, whose sagging pack draws more (BatteryTest); for planning, not for flight.
double HoverEnduranceS(const Airframe& a);

/// The thesis airframe (Table A.1). Its k_T = 0.001 and k_D = 0.00002 would hover at 25 rad/s
/// if read per (rad/s)^2; they are read as per (normalised rotor speed)^2 with the normalised
/// speed w / 60, i.e. k_T = 0.001 / 3600 N/(rad/s)^2, which hovers at 1515 rad/s (14 500 rpm),
/// typical of a 250-class quadrotor with 5-inch propellers. Motor and battery constants are not
/// in the thesis: a 2300 KV motor and a 3S pack whose capacity is calibrated so that hovering
/// drains it in about 1020 s (thesis scenario 3.1). Table A.1's I_z = 0.0014 exceeds
/// I_x + I_y = 0.0013, which no rigid body does (a flat one has I_z = I_x + I_y); it is kept as
/// published since the attitude dynamics do not depend on it being physical.
Airframe ThesisAirframe();

/// A 1.5 kg search-and-rescue quadrotor of the 450-550 mm class: 920 KV motors, 10-inch
/// propellers, 4S 5.2 Ah LiPo. The figures are typical of
/// published data for such airframes (e.g. the DJI F450/F550 kits with 2212 920 KV motors and
/// 10x4.5 propellers draw 5-6 A per motor in hover at 1.5 kg, and 4S 5000 mAh packs are their
/// usual battery); they are a plausible airframe, not a specific product.
Airframe Sar15Airframe();

/// Every airframe, by the name scenarios use.
const std::vector<Airframe>& AllAirframes();
/// Looks an airframe up by the name scenarios use ("thesis", "sar_1_5kg").
bool AirframeByName(const std::string& name, Airframe* out);

/// Allocation between rotor thrusts and (collective thrust, body torques) for the X layout.
class Mixer {
 public:
  explicit Mixer(const Airframe& a);
  /// [T, tau_x, tau_y, tau_z] (N, N m, body frame) from the four rotor thrusts.
  Eigen::Vector4d Wrench(const Eigen::Vector4d& rotor_thrust_n) const {
    return A_ * rotor_thrust_n;
  }
  /// Rotor thrusts that produce a wrench, clamped to [0, max_thrust_n].
  Eigen::Vector4d Allocate(const Eigen::Vector4d& wrench, double max_thrust_n) const;
  const Eigen::Matrix4d& matrix() const { return A_; }
  const Eigen::Matrix4d& inverse() const { return A_inv_; }

 private:
  Eigen::Matrix4d A_;
  Eigen::Matrix4d A_inv_;
};

/// Thesis eq. 2.52 for the X layout: throttle in [0, 1] and attitude commands in [-1, 1] to
/// ESC pulse widths in [1000, 2000] us (idle 1000 us).
std::array<double, kRotors> PwmFromCommands(double throttle, double roll, double pitch, double yaw);
/// ESC: pulse width to duty cycle in [0, 1] (1000 us idle = 0, 2000 us = 1).
double DutyFromPwm(double pwm_us);
/// Inverse of DutyFromPwm.
double PwmFromDuty(double duty);

}  // namespace swarm::physics
