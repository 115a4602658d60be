// The double-loop flight controller (LQR or optimal backstepping) down to ESC pulse widths.
#include "swarm/control/controller.hpp"

#include <algorithm>
#include <cmath>

#include "swarm/control/lqr.hpp"
#include "swarm/physics/motor.hpp"

namespace swarm::control {
namespace {

bool Positive(const Eigen::Vector3d& v) { return (v.array() > 0.0).all() && v.allFinite(); }
bool NonNegative(const Eigen::Vector3d& v) { return (v.array() >= 0.0).all() && v.allFinite(); }

bool Finite(const physics::RigidBodyState& s) {
  return s.p_W.allFinite() && s.v_W.allFinite() && s.q_WB.coeffs().allFinite() && s.w_B.allFinite();
}

}  // namespace

Eigen::Vector3d AttitudeError(const Eigen::Quaterniond& q, const Eigen::Quaterniond& q_d) {
  // Reduced attitude first: the shortest rotation taking the body z axis to the desired one,
  // which is what keeps the vehicle in the air; then the remaining yaw about z_B. A large yaw
  // error (a spinning, damaged vehicle) then never distorts the tilt correction.
  const Eigen::Vector3d z = q * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d z_d = q_d * Eigen::Vector3d::UnitZ();
  const Eigen::Quaterniond tilt_W = Eigen::Quaterniond::FromTwoVectors(z, z_d);
  const Eigen::Quaterniond tilt_B = q.conjugate() * tilt_W * q;  // the same rotation, in B
  Eigen::Quaterniond yaw = (tilt_W * q).conjugate() * q_d;       // about z_B only
  if (yaw.w() < 0.0) yaw.coeffs() = -yaw.coeffs();               // the shorter way round
  Eigen::Vector3d e = tilt_B.w() < 0.0 ? Eigen::Vector3d(-tilt_B.vec()) : tilt_B.vec();
  e.z() += yaw.z();
  return e;
}

const char* ToString(ControlLaw law) { return law == ControlLaw::kLqr ? "lqr" : "obs"; }

bool ControllerParams::IsValid(std::string* error) const {
  auto fail = [error](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (law == ControlLaw::kLqr) {
    if (!Positive(lqr.position_kp) || !Positive(lqr.position_kd) || !Positive(lqr.attitude_kq) ||
        !NonNegative(lqr.attitude_kw)) {
      return fail("LQR gains must be positive (attitude rate gains non-negative)");
    }
  } else if (!Positive(obs.attitude_c1) || !Positive(obs.attitude_c2) ||
             !Positive(obs.position_c1) || !Positive(obs.position_c2) ||
             !(obs.position_lambda_s2 > 0.0)) {
    return fail("backstepping gains must be positive");
  }
  if (!(max_tilt_rad > 0.0 && max_tilt_rad < 1.5) || !(max_rate_rad_s > 0.0) ||
      !(max_accel_m_s2 > 0.0)) {
    return fail("limits must be positive, tilt below 1.5 rad");
  }
  return true;
}

LqrGains DesignLqr(const physics::Airframe& a,
                   const Eigen::Vector3d& position_q,
                   const Eigen::Vector3d& velocity_q,
                   const Eigen::Vector3d& attitude_q,
                   const Eigen::Vector3d& rate_q) {
  LqrGains g;
  for (int i = 0; i < 3; ++i) {
    // Position (eq. 3.12 with the acceleration as input): x = [e_p, e_v].
    Eigen::Matrix2d A;
    A << 0, 1, 0, 0;
    Eigen::Vector2d B(0, 1);
    const LqrResult p = LinearQuadraticRegulator(
        A, B, Eigen::Vector2d(position_q(i), velocity_q(i)).asDiagonal().toDenseMatrix(),
        Eigen::MatrixXd::Identity(1, 1));
    g.position_kp(i) = p.K(0, 0);
    g.position_kd(i) = p.K(0, 1);
    // Attitude (eq. 3.11): q' = w / 2, w' = tau / J; the torque weight is scaled by J^2 so the
    // weights read as angular-acceleration weights, the same for any airframe.
    Eigen::Matrix2d Aa;
    Aa << 0, 0.5, 0, 0;
    const double J = a.inertia_kgm2(i);
    Eigen::Vector2d Ba(0, 1.0 / J);
    const LqrResult q = LinearQuadraticRegulator(
        Aa, Ba, Eigen::Vector2d(attitude_q(i), rate_q(i)).asDiagonal().toDenseMatrix(),
        Eigen::MatrixXd::Constant(1, 1, 1.0 / (J * J)));
    g.attitude_kq(i) = q.K(0, 0);
    g.attitude_kw(i) = q.K(0, 1);
  }
  return g;
}

LqrGains ThesisLqrGains(const physics::Airframe& a) {
  LqrGains g;
  g.attitude_kq = Eigen::Vector3d(0.02, 0.02, 6.25);
  g.attitude_kw = Eigen::Vector3d(0.16, 0.16, 0.25);
  const double k = physics::kGravity;
  g.position_kp = Eigen::Vector3d(5.6 * k, 5.6 * k, 3.16 / a.mass_kg);
  g.position_kd = Eigen::Vector3d(0.15 * k, 0.15 * k, 0.9 / a.mass_kg);
  return g;
}

ObsGains ThesisObsGains() {
  ObsGains g;
  g.attitude_c1 = Eigen::Vector3d(0.8, 0.8, 0.5);
  g.attitude_c2 = Eigen::Vector3d(0.1, 0.1, 1.2);
  g.position_c1 = Eigen::Vector3d(0.2, 0.2, 3.0);
  g.position_c2 = Eigen::Vector3d(0.1, 0.1, 1.5);
  g.position_lambda_s2 = 1.0;
  return g;
}

FlightController::FlightController(const physics::Airframe& airframe,
                                   const ControllerParams& params)
    : airframe_(airframe), params_(params), mixer_(airframe) {
  const double full = airframe.battery.cells * 4.2;
  const double w = physics::SteadyState(airframe.motor, airframe.k_drag_nm_s2, full).speed_rad_s;
  max_rotor_thrust_n_ = airframe.k_thrust_n_s2 * w * w;
}

Eigen::Vector3d FlightController::PositionLaw(const physics::RigidBodyState& s,
                                              const FlatOutput& sp) const {
  const Eigen::Vector3d e_p = sp.p_W - s.p_W;
  if (params_.law == ControlLaw::kLqr) {
    const LqrGains& g = params_.lqr;
    return sp.a_W + g.position_kp.cwiseProduct(e_p) + g.position_kd.cwiseProduct(sp.v_W - s.v_W);
  }
  const ObsGains& g = params_.obs;
  const Eigen::Vector3d v_d = g.position_c1.cwiseProduct(e_p) + sp.v_W;  // eq. 3.21
  const Eigen::Vector3d e2 = v_d - s.v_W;
  const Eigen::Vector3d c1_sq = g.position_c1.cwiseProduct(g.position_c1);
  return sp.a_W + (Eigen::Vector3d::Constant(g.position_lambda_s2) - c1_sq).cwiseProduct(e_p) +
         (g.position_c1 + g.position_c2).cwiseProduct(e2);
}

Eigen::Vector3d FlightController::AttitudeLaw(const physics::RigidBodyState& s,
                                              const Eigen::Quaterniond& q_d,
                                              const Eigen::Vector3d& w_ff_B,
                                              double dt) {
  const Eigen::Vector3d& J = airframe_.inertia_kgm2;
  const Eigen::Vector3d q_e13 = AttitudeError(s.q_WB, q_d);
  const Eigen::Vector3d gyro = s.w_B.cross(J.cwiseProduct(s.w_B));
  if (params_.law == ControlLaw::kLqr) {
    const LqrGains& g = params_.lqr;
    return g.attitude_kq.cwiseProduct(q_e13) + g.attitude_kw.cwiseProduct(w_ff_B - s.w_B) + gyro;
  }
  const ObsGains& g = params_.obs;
  Eigen::Vector3d w_d = g.attitude_c1.cwiseProduct(q_e13) + w_ff_B;  // eq. 3.18
  w_d = w_d.cwiseMax(-params_.max_rate_rad_s).cwiseMin(params_.max_rate_rad_s);
  const Eigen::Vector3d dw_d =
      have_previous_ ? Eigen::Vector3d((w_d - previous_w_d_) / dt) : Eigen::Vector3d::Zero();
  previous_w_d_ = w_d;
  have_previous_ = true;
  return J.cwiseProduct(g.attitude_c2.cwiseProduct(w_d - s.w_B) + dw_d) + gyro;  // eq. 3.19
}

void FlightController::Actuate(double thrust_n,
                               const Eigen::Vector3d& torque_B,
                               double battery_voltage_v) {
  Eigen::Vector4d wrench(thrust_n, torque_B.x(), torque_B.y(), torque_B.z());
  Eigen::Vector4d f = mixer_.inverse() * wrench;
  const auto fits = [&](const Eigen::Vector4d& x) {
    return x.minCoeff() >= 0.0 && x.maxCoeff() <= max_rotor_thrust_n_;
  };
  out_.saturated = !fits(f);
  if (out_.saturated) {
    // Yaw is the least important axis: keep as much of it as still fits (bisection on its
    // share), all of it gone if even that does not help; what remains is clamped.
    const Eigen::Vector4d yaw_part = mixer_.inverse().col(3) * wrench(3);
    const Eigen::Vector4d rest = f - yaw_part;
    double lo = 0.0, hi = 1.0;
    if (fits(rest)) {
      for (int k = 0; k < 12; ++k) {
        const double mid = 0.5 * (lo + hi);
        (fits(rest + mid * yaw_part) ? lo : hi) = mid;
      }
    }
    f = rest + lo * yaw_part;
  }
  f = f.cwiseMax(0.0).cwiseMin(max_rotor_thrust_n_);
  out_.rotor_thrust_n = f;
  for (int i = 0; i < physics::kRotors; ++i) {
    const double w = std::sqrt(f(i) / airframe_.k_thrust_n_s2);
    const double v = physics::VoltageForSpeed(airframe_.motor, airframe_.k_drag_nm_s2, w);
    out_.pwm_us[i] = physics::PwmFromDuty(v / battery_voltage_v);
  }
}

bool FlightController::Update(const physics::RigidBodyState& s,
                              const FlatOutput& sp,
                              double battery_voltage_v,
                              double dt,
                              const Eigen::Vector2d& avoidance_W) {
  if (!Finite(s) || !sp.p_W.allFinite() || !sp.v_W.allFinite() || !sp.a_W.allFinite() ||
      !(battery_voltage_v > 0.0) || !(dt > 0.0)) {
    out_ = ControlOutput{};
    return false;
  }
  const double m = airframe_.mass_kg;
  const double g = physics::kGravity;
  Eigen::Vector3d a = PositionLaw(s, sp);
  // Feedforward of the body drag (eq. 2.8) at the reference velocity, still air assumed.
  const double k_drag = 0.5 * airframe_.air_density_kg_m3 * airframe_.body_drag_area_m2 *
                        airframe_.body_drag_coefficient / m;
  a += k_drag * sp.v_W.norm() * sp.v_W;
  if (avoidance_W.allFinite() && avoidance_W.squaredNorm() > 0.0) {
    const double b = std::min(1.0, avoidance_W.norm() / params_.max_accel_m_s2);
    a.head<2>() = (1.0 - b) * a.head<2>() + avoidance_W;
  }
  // Limits: horizontal acceleration, then the tilt of the thrust direction; never ask for
  // less than a twentieth of g up (a quadrotor cannot pull down).
  const double ah = a.head<2>().norm();
  if (ah > params_.max_accel_m_s2) a.head<2>() *= params_.max_accel_m_s2 / ah;
  Eigen::Vector3d f = a + g * Eigen::Vector3d::UnitZ();
  f.z() = std::max(f.z(), 0.05 * g);
  const double fh = f.head<2>().norm();
  const double fh_max = f.z() * std::tan(params_.max_tilt_rad);
  if (fh > fh_max) f.head<2>() *= fh_max / fh;
  out_.a_cmd_W = f - g * Eigen::Vector3d::UnitZ();

  FlatOutput y = sp;
  y.a_W = out_.a_cmd_W;
  const FlatState x = StateFromFlat(y, m, s.q_WB);
  out_.q_d = x.q_WB;
  // Thrust along the body axis as it is now: what actually pushes along f.
  const Eigen::Vector3d z_B = s.q_WB * Eigen::Vector3d::UnitZ();
  out_.thrust_n = std::max(0.0, m * f.dot(z_B));
  out_.torque_B = AttitudeLaw(s, x.q_WB, x.w_B, dt);
  Actuate(out_.thrust_n, out_.torque_B, battery_voltage_v);
  return true;
}

FlatOutput EmergencyLandingSetpoint(const Eigen::Vector2d& hold_W,
                                    const physics::RigidBodyState& s,
                                    double descent_rate_m_s,
                                    double yaw_rad) {
  FlatOutput y;
  // The height error is kept at zero so that only the descent rate is tracked.
  y.p_W = Eigen::Vector3d(hold_W.x(), hold_W.y(), s.p_W.z());
  y.v_W = Eigen::Vector3d(0.0, 0.0, -std::abs(descent_rate_m_s));
  y.yaw_rad = yaw_rad;
  return y;
}

}  // namespace swarm::control
