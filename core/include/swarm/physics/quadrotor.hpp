// The full quadrotor: rigid body (RK4), four ESC-driven brushless motors, battery, body drag,
// rotor gyroscopic and reaction torques, terrain contact. Pure and deterministic.
#pragma once

#include <array>

#include "swarm/physics/airframe.hpp"
#include "swarm/physics/battery.hpp"
#include "swarm/physics/faults.hpp"
#include "swarm/physics/motor.hpp"
#include "swarm/physics/rigid_body.hpp"
#include "swarm/physics/terrain.hpp"

namespace swarm::physics {

struct QuadrotorState {
  double time_s = 0.0;
  RigidBodyState body;
  std::array<MotorState, kRotors> motors{};
  BatteryState battery;
  bool landed = true;
  bool crashed = false;              ///< touched down faster than safe, or tilted over
  double touchdown_speed_m_s = 0.0;  ///< speed at the last touchdown
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();  ///< wind used in the last step
  Eigen::Vector4d rotor_thrust_n = Eigen::Vector4d::Zero();
};

struct QuadrotorOptions {
  double dt_s = 0.001;                ///< physics step (1 kHz)
  int motor_substeps = 2;             ///< semi-implicit motor sub-steps per physics step
  double max_landing_tilt_rad = 0.5;  ///< touching down more tilted than this is a crash

  bool IsValid(std::string* error) const;
};

class Quadrotor {
 public:
  /// `terrain` may be null (flat ground at z = 0); it must outlive the quadrotor.
  Quadrotor(const Airframe& airframe, const Terrain* terrain, const QuadrotorOptions& options);

  /// Places the vehicle at rest at p_W (on the ground if p_W is at or below it), yaw about z.
  void Reset(const Eigen::Vector3d& p_W, double yaw_rad);
  /// Sets the motors to the steady state that hovers at the current battery voltage.
  void TrimHover();

  /// One step driven through the ESCs: pulse widths in [1000, 2000] us.
  void StepPwm(const std::array<double, kRotors>& pwm_us,
               const Eigen::Vector3d& wind_W,
               const ActiveFaults& faults);
  /// One step with rotor speeds imposed (ideal actuators), for controller design and tests;
  /// the battery is drained by the steady-state current of those speeds.
  void StepRotorSpeeds(const std::array<double, kRotors>& speed_rad_s,
                       const Eigen::Vector3d& wind_W,
                       const ActiveFaults& faults);

  const QuadrotorState& state() const { return state_; }
  QuadrotorState* mutable_state() { return &state_; }
  const Airframe& airframe() const { return airframe_; }
  const QuadrotorOptions& options() const { return options_; }
  /// ESC duty that holds hover rotor speed at the present battery voltage (1 if it cannot).
  double HoverDuty() const;
  /// Ground height under the vehicle.
  double GroundHeight() const;

 private:
  void Integrate(const std::array<double, kRotors>& w0,
                 const std::array<double, kRotors>& w1,
                 const Eigen::Vector3d& wind_W,
                 const ActiveFaults& faults);
  void Contact(const Eigen::Vector2d& xy_before);
  void Rest(double ground_m);

  Airframe airframe_;
  const Terrain* terrain_;
  QuadrotorOptions options_;
  QuadrotorState state_;
};

}  // namespace swarm::physics
