// 6-DOF rigid body with quaternion attitude (thesis eq. 2.27-2.29) and a fixed-step RK4.
//   p' = v,  v' = f_W / m,  q' = 1/2 q (x) (0, w_B),  J w_B' = tau_B - w_B x (J w_B)
// with the body's principal axes along B, so J is diagonal.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace swarm::physics {

struct RigidBodyState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();             ///< position of B's origin in W
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();             ///< velocity in W
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< rotates B into W
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();             ///< angular velocity, body frame
};

/// Total force in W (gravity included) and torque about the centre of mass in B.
struct Wrench {
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d tau_B = Eigen::Vector3d::Zero();
};

namespace internal {

struct Derivative {
  Eigen::Vector3d dp, dv;
  Eigen::Vector4d dq;  // [w, x, y, z]
  Eigen::Vector3d dw;
};

inline Eigen::Vector4d Coeffs(const Eigen::Quaterniond& q) {
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

inline Derivative Evaluate(const RigidBodyState& s,
                           const Wrench& u,
                           double inv_mass,
                           const Eigen::Vector3d& J,
                           const Eigen::Vector3d& J_inv) {
  Derivative d;
  d.dp = s.v_W;
  d.dv = u.f_W * inv_mass;
  const Eigen::Quaterniond& q = s.q_WB;
  const Eigen::Vector3d& w = s.w_B;
  // 1/2 q (x) (0, w)
  d.dq = 0.5 * Eigen::Vector4d(-q.x() * w.x() - q.y() * w.y() - q.z() * w.z(),
                               q.w() * w.x() + q.y() * w.z() - q.z() * w.y(),
                               q.w() * w.y() - q.x() * w.z() + q.z() * w.x(),
                               q.w() * w.z() + q.x() * w.y() - q.y() * w.x());
  d.dw = J_inv.cwiseProduct(u.tau_B - w.cross(J.cwiseProduct(w)));
  return d;
}

inline RigidBodyState Advance(const RigidBodyState& s, const Derivative& d, double h) {
  RigidBodyState o;
  o.p_W = s.p_W + h * d.dp;
  o.v_W = s.v_W + h * d.dv;
  const Eigen::Vector4d q = Coeffs(s.q_WB) + h * d.dq;
  o.q_WB = Eigen::Quaterniond(q(0), q(1), q(2), q(3));
  o.w_B = s.w_B + h * d.dw;
  return o;
}

}  // namespace internal

/// One classical RK4 step of length dt. `wrench(tau, state)` gives the wrench at time tau in
/// [0, dt] into the step and the stage state. The quaternion is renormalised at the end.
/// CAUTION: performance-sensitive inner loop code; keep allocations out.
template <typename WrenchFn>
void StepRk4(double mass_kg,
             const Eigen::Vector3d& inertia_kgm2,
             double dt,
             WrenchFn&& wrench,
             RigidBodyState* s) {
  using internal::Advance;
  using internal::Evaluate;
  const double im = 1.0 / mass_kg;
  const Eigen::Vector3d J_inv = inertia_kgm2.cwiseInverse();
  const RigidBodyState& x0 = *s;
  const internal::Derivative k1 = Evaluate(x0, wrench(0.0, x0), im, inertia_kgm2, J_inv);
  const RigidBodyState x1 = Advance(x0, k1, 0.5 * dt);
  const internal::Derivative k2 = Evaluate(x1, wrench(0.5 * dt, x1), im, inertia_kgm2, J_inv);
  const RigidBodyState x2 = Advance(x0, k2, 0.5 * dt);
  const internal::Derivative k3 = Evaluate(x2, wrench(0.5 * dt, x2), im, inertia_kgm2, J_inv);
  const RigidBodyState x3 = Advance(x0, k3, dt);
  const internal::Derivative k4 = Evaluate(x3, wrench(dt, x3), im, inertia_kgm2, J_inv);
  const double w = dt / 6.0;
  RigidBodyState out;
  out.p_W = x0.p_W + w * (k1.dp + 2.0 * k2.dp + 2.0 * k3.dp + k4.dp);
  out.v_W = x0.v_W + w * (k1.dv + 2.0 * k2.dv + 2.0 * k3.dv + k4.dv);
  const Eigen::Vector4d q =
      internal::Coeffs(x0.q_WB) + w * (k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq);
  out.q_WB = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized();
  out.w_B = x0.w_B + w * (k1.dw + 2.0 * k2.dw + 2.0 * k3.dw + k4.dw);
  *s = out;
}

}  // namespace swarm::physics
