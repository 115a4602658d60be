// The rigid body and its RK4: invariants of torque-free motion, convergence order, free fall.
#include "swarm/physics/rigid_body.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "swarm/physics/airframe.hpp"

namespace swarm::physics {
namespace {

const Eigen::Vector3d kJ(0.00065, 0.00075, 0.0014);  // asymmetric: a real tumble

RigidBodyState Tumbling() {
  RigidBodyState s;
  s.w_B = Eigen::Vector3d(2.0, -1.0, 3.0);  // rad/s, near neither principal axis
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()));
  return s;
}

auto kNoWrench = [](double, const RigidBodyState&) { return Wrench{}; };

double Energy(const RigidBodyState& s) { return 0.5 * s.w_B.dot(kJ.cwiseProduct(s.w_B)); }
Eigen::Vector3d MomentumW(const RigidBodyState& s) { return s.q_WB * kJ.cwiseProduct(s.w_B); }

TEST(RigidBodyTest, QuaternionNormStaysUnitOver1e5Steps) {
  RigidBodyState s = Tumbling();
  // A torque that changes with time keeps the attitude moving in every direction.
  auto torque = [](double, const RigidBodyState& x) {
    Wrench u;
    u.tau_B = Eigen::Vector3d(1e-4 * std::sin(x.p_W.x()), 2e-4, -1e-4);
    return u;
  };
  double worst = 0.0;
  for (int k = 0; k < 100000; ++k) {
    StepRk4(1.0, kJ, 1e-3, torque, &s);
    worst = std::max(worst, std::abs(s.q_WB.norm() - 1.0));
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(RigidBodyTest, TorqueFreeRotationConservesEnergyAndMomentum) {
  RigidBodyState s = Tumbling();
  const double e0 = Energy(s);
  const Eigen::Vector3d h0 = MomentumW(s);
  for (int k = 0; k < 10000; ++k) StepRk4(1.0, kJ, 1e-3, kNoWrench, &s);  // 10 s
  EXPECT_LE(std::abs(Energy(s) - e0) / e0, 1e-9);
  EXPECT_LE((MomentumW(s) - h0).norm() / h0.norm(), 1e-9);
  // The body did tumble: its body-frame rate changed a lot.
  EXPECT_GT((s.w_B - Tumbling().w_B).norm(), 0.5);
}

// Integrates torque-free motion for 2 s and returns the final body rate.
Eigen::Vector3d RateAfter2s(double dt) {
  RigidBodyState s = Tumbling();
  const int n = static_cast<int>(std::lround(2.0 / dt));
  for (int k = 0; k < n; ++k) StepRk4(1.0, kJ, dt, kNoWrench, &s);
  return s.w_B;
}

TEST(RigidBodyTest, Rk4IsFourthOrder) {
  const Eigen::Vector3d reference = RateAfter2s(1.25e-4);
  const double e1 = (RateAfter2s(0.02) - reference).norm();
  const double e2 = (RateAfter2s(0.01) - reference).norm();
  const double e3 = (RateAfter2s(0.005) - reference).norm();
  // Halving the step divides the error by 2^4 = 16.
  EXPECT_NEAR(e1 / e2, 16.0, 2.0) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 16.0, 2.0) << e2 << " " << e3;
}

TEST(RigidBodyTest, FreeFallIsExact) {
  RigidBodyState s;
  s.p_W = Eigen::Vector3d(1.0, 2.0, 100.0);
  s.v_W = Eigen::Vector3d(3.0, 0.0, 0.0);
  auto gravity = [](double, const RigidBodyState&) {
    Wrench u;
    u.f_W = Eigen::Vector3d(0.0, 0.0, -0.26 * kGravity);
    return u;
  };
  for (int k = 0; k < 3000; ++k) StepRk4(0.26, kJ, 1e-3, gravity, &s);
  const double t = 3.0;
  EXPECT_NEAR(s.p_W.z(), 100.0 - 0.5 * kGravity * t * t, 1e-9);
  EXPECT_NEAR(s.p_W.x(), 1.0 + 3.0 * t, 1e-9);
  EXPECT_NEAR(s.v_W.z(), -kGravity * t, 1e-9);
  EXPECT_DOUBLE_EQ(s.p_W.y(), 2.0);
}

}  // namespace
}  // namespace swarm::physics
