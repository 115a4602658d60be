// The double-loop flight controller of thesis chapter 3: a position loop gives the commanded
// acceleration, differential flatness turns it into thrust and attitude, an attitude loop gives
// body torques, the X mixer rotor thrusts, and a motor model the ESC pulse widths.
//
// Two laws, same structure:
// - LQR (eq. 3.11-3.14): per-axis gains, position a = a_d + k_p e_p + k_d e_v; attitude
//   tau = k_q q_e + k_w (w_d - w) + w x J w, with q_e the vector part of q^-1 (x) q_d.
// - Optimal backstepping (eq. 3.15-3.22): attitude w_d = sign(q_e0) c1A q_e + w_ff,
//   tau = J (c2A (w_d - w) + dw_d/dt) + w x J w (eq. 3.18-3.19); position from
//   V_P = 1/2 lambda e1'e1 + 1/2 e2'e2 with e1 = p_d - p, e2 = v_d - v, v_d = c1P e1 + v_ref:
//   a = a_ref + (lambda - c1P^2) e1 + (c1P + c2P) e2. The weight lambda [1/s^2] makes V_P
//   dimensionally consistent; lambda = 1 s^-2 gives the thesis' eq. 3.23, which as printed adds
//   metres to metres per second squared.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "swarm/control/flatness.hpp"
#include "swarm/physics/airframe.hpp"
#include "swarm/physics/rigid_body.hpp"

namespace swarm::control {

enum class ControlLaw { kLqr, kObs };
const char* ToString(ControlLaw law);

struct LqrGains {
  Eigen::Vector3d position_kp = Eigen::Vector3d::Constant(2.0);  ///< 1/s^2
  Eigen::Vector3d position_kd = Eigen::Vector3d::Constant(2.2);  ///< 1/s
  Eigen::Vector3d attitude_kq = Eigen::Vector3d::Zero();         ///< N m per unit quaternion error
  Eigen::Vector3d attitude_kw = Eigen::Vector3d::Zero();         ///< N m per rad/s
};

/// Defaults: the knee of the NSGA-II front of `swarm_tune --airframe thesis --population 48
/// --generations 60 --seed 42` (docs/control.md), rounded to three digits.
struct ObsGains {
  Eigen::Vector3d attitude_c1 = Eigen::Vector3d(26.8, 26.8, 11.6);  ///< 1/s
  Eigen::Vector3d attitude_c2 = Eigen::Vector3d(15.2, 15.2, 3.38);  ///< 1/s
  Eigen::Vector3d position_c1 = Eigen::Vector3d(1.65, 1.65, 1.56);  ///< 1/s
  Eigen::Vector3d position_c2 = Eigen::Vector3d(1.87, 1.87, 1.82);  ///< 1/s
  double position_lambda_s2 = 1.0;                                  ///< weight of e1 in V_P, 1/s^2
};

struct ControllerParams {
  ControlLaw law = ControlLaw::kObs;
  LqrGains lqr;
  ObsGains obs;
  double max_tilt_rad = physics::kEnvelopeTiltRad;  ///< thrust direction within this of up
  double max_rate_rad_s = 8.0;                      ///< commanded body rates
  double max_accel_m_s2 = 8.0;                      ///< commanded horizontal acceleration

  bool IsValid(std::string* error) const;
};

/// Gains computed by LQR (CARE) for `airframe` from per-axis weights: position state
/// [e_p, e_v] with the acceleration as input; attitude state [q_e, w] with the torque as input
/// (eq. 3.11). The defaults give a position loop near 1.4 rad/s and an attitude loop near
/// 12 rad/s, inside the motors' bandwidth.
LqrGains DesignLqr(const physics::Airframe& airframe,
                   const Eigen::Vector3d& position_q = Eigen::Vector3d(4.0, 4.0, 6.0),
                   const Eigen::Vector3d& velocity_q = Eigen::Vector3d(1.0, 1.0, 1.0),
                   const Eigen::Vector3d& attitude_q = Eigen::Vector3d(3.0e4, 3.0e4, 4.0e3),
                   const Eigen::Vector3d& rate_q = Eigen::Vector3d(60.0, 60.0, 20.0));

/// Thesis Table 3.1 as gains of this structure: attitude K1 = [0.02 0.02 6.25] N m per unit
/// quaternion, K2 = [0.16 0.16 0.25] N m s; position K1 = [5.6 5.6 3.16], K2 = [0.15 0.15 0.9]
/// acting through eq. 3.12, i.e. times g on x and y and divided by the mass on z.
LqrGains ThesisLqrGains(const physics::Airframe& airframe);
/// Thesis Table 3.2: attitude c1 = [0.8 0.8 0.5], c2 = [0.1 0.1 1.2]; position
/// c1 = [0.2 0.2 3], c2 = [0.1 0.1 1.5]; lambda = 1 s^-2 (eq. 3.23).
ObsGains ThesisObsGains();

struct ControlOutput {
  std::array<double, physics::kRotors> pwm_us = {1000.0, 1000.0, 1000.0, 1000.0};
  Eigen::Vector4d rotor_thrust_n = Eigen::Vector4d::Zero();
  double thrust_n = 0.0;
  Eigen::Vector3d torque_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_cmd_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_d = Eigen::Quaterniond::Identity();
  bool saturated = false;  ///< a rotor hit zero or full thrust
};

class FlightController {
 public:
  FlightController(const physics::Airframe& airframe, const ControllerParams& params);

  /// One control update from the estimated state and the setpoint, with the pack voltage the
  /// ESCs see. Returns false, leaving the ESCs at idle, if no executable output exists
  /// (non-finite input, no voltage); the caller then fails safe.
  /// `avoidance_W` is a reactive avoidance acceleration (ReactiveAvoidance, eq. 3.28): it has
  /// priority over tracking, blended in as a_h = (1 - b) a_track + a_avoid with
  /// b = |a_avoid| / max_accel_m_s2 (at most 1), so a stiff position loop cannot pull the
  /// vehicle back into what it is dodging.
  bool Update(const physics::RigidBodyState& estimate,
              const FlatOutput& setpoint,
              double battery_voltage_v,
              double dt_s,
              const Eigen::Vector2d& avoidance_W = Eigen::Vector2d::Zero());
  const ControlOutput& output() const { return out_; }
  const ControllerParams& params() const { return params_; }
  /// Forgets the derivative memory (after a mode change).
  void Reset() { have_previous_ = false; }

 private:
  Eigen::Vector3d PositionLaw(const physics::RigidBodyState& s, const FlatOutput& sp) const;
  Eigen::Vector3d AttitudeLaw(const physics::RigidBodyState& s,
                              const Eigen::Quaterniond& q_d,
                              const Eigen::Vector3d& w_ff_B,
                              double dt_s);
  void Actuate(double thrust_n, const Eigen::Vector3d& torque_B, double battery_voltage_v);

  physics::Airframe airframe_;
  ControllerParams params_;
  physics::Mixer mixer_;
  double max_rotor_thrust_n_;
  ControlOutput out_;
  Eigen::Vector3d previous_w_d_ = Eigen::Vector3d::Zero();
  bool have_previous_ = false;
};

/// Attitude error as the vector part of a quaternion, body frame: the tilt (shortest rotation
/// of z_B onto the desired z) plus the residual yaw about z_B.
Eigen::Vector3d AttitudeError(const Eigen::Quaterniond& q_WB, const Eigen::Quaterniond& q_d);

/// Setpoint of an emergency landing: hold (x, y) and descend at `descent_rate_m_s`.
FlatOutput EmergencyLandingSetpoint(const Eigen::Vector2d& hold_W,
                                    const physics::RigidBodyState& estimate,
                                    double descent_rate_m_s,
                                    double yaw_rad);

}  // namespace swarm::control
