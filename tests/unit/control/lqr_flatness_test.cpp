// CARE/LQR against known answers, and the flatness maps.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "swarm/control/flatness.hpp"
#include "swarm/control/lqr.hpp"
#include "swarm/physics/airframe.hpp"

namespace swarm::control {
namespace {

TEST(LqrTest, DoubleIntegratorKnownAnswer) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const LqrResult r = LinearQuadraticRegulator(A, B, Eigen::MatrixXd::Identity(2, 2),
                                               Eigen::MatrixXd::Identity(1, 1));
  ASSERT_TRUE(r.ok) << r.message;
  const double s3 = std::sqrt(3.0);
  Eigen::MatrixXd S(2, 2);
  S << s3, 1, 1, s3;
  EXPECT_TRUE(r.S.isApprox(S, 1e-10)) << r.S;
  EXPECT_NEAR(r.K(0, 0), 1.0, 1e-10);
  EXPECT_NEAR(r.K(0, 1), s3, 1e-10);
  EXPECT_LT(SpectralAbscissa(A - B * r.K), 0.0);
}

TEST(LqrTest, RandomSystemsSolveTheRiccatiEquation) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::MatrixXd A(4, 4), B(4, 2);
    for (int i = 0; i < 16; ++i) A.data()[i] = n(rng);
    for (int i = 0; i < 8; ++i) B.data()[i] = n(rng);
    Eigen::MatrixXd M(4, 4);
    for (int i = 0; i < 16; ++i) M.data()[i] = n(rng);
    const Eigen::MatrixXd Q = M * M.transpose() + 0.1 * Eigen::MatrixXd::Identity(4, 4);
    const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(2, 2) * (0.5 + trial % 3);
    const LqrResult r = LinearQuadraticRegulator(A, B, Q, R);
    ASSERT_TRUE(r.ok) << "trial " << trial << ": " << r.message;
    const Eigen::MatrixXd res =
        A.transpose() * r.S + r.S * A - r.S * B * R.inverse() * B.transpose() * r.S + Q;
    EXPECT_LE(res.cwiseAbs().maxCoeff(), 1e-8 * std::max(1.0, r.S.norm())) << trial;
    EXPECT_LT(SpectralAbscissa(A - B * r.K), 0.0) << trial;
  }
}

TEST(LqrTest, RefusesWhatHasNoSolution) {
  Eigen::MatrixXd A(1, 1), B(1, 1), Q(1, 1), R(1, 1);
  A << 1.0;  // unstable
  B << 0.0;  // and not controllable
  Q << 1.0;
  R << 1.0;
  EXPECT_FALSE(LinearQuadraticRegulator(A, B, Q, R).ok);
  B << 1.0;
  R << -1.0;
  const LqrResult r = LinearQuadraticRegulator(A, B, Q, R);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "R is not positive definite");
  EXPECT_EQ(LinearQuadraticRegulator(A, Eigen::MatrixXd(2, 1), Q, R).message,
            "matrix sizes do not agree");
}

FlatOutput Sample(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  FlatOutput y;
  y.a_W = Eigen::Vector3d(3 * u(rng), 3 * u(rng), 3 * u(rng));
  y.j_W = Eigen::Vector3d(5 * u(rng), 5 * u(rng), 5 * u(rng));
  y.yaw_rad = 3.0 * u(rng);
  y.yaw_rate_rad_s = u(rng);
  return y;
}

TEST(FlatnessTest, RoundTripRecoversAccelerationYawAndRates) {
  std::mt19937 rng(3);
  const double m = 0.26;
  for (int k = 0; k < 10000; ++k) {
    const FlatOutput y = Sample(rng);
    const FlatState x = StateFromFlat(y, m);
    ASSERT_FALSE(x.free_fall);
    EXPECT_NEAR(x.q_WB.norm(), 1.0, 1e-12);
    const FlatOutput back = FlatFromState(x, m, y.p_W, y.v_W);
    EXPECT_TRUE(back.a_W.isApprox(y.a_W, 1e-9)) << k;
    EXPECT_NEAR(std::remainder(back.yaw_rad - y.yaw_rad, 2 * M_PI), 0.0, 1e-9) << k;
    EXPECT_NEAR(back.yaw_rate_rad_s, y.yaw_rate_rad_s, 1e-9) << k;
    // Jerk along the thrust changes the thrust, not the attitude: only its normal part returns.
    const Eigen::Vector3d z = (y.a_W + physics::kGravity * Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d j_perp = y.j_W - y.j_W.dot(z) * z;
    EXPECT_TRUE((back.j_W - j_perp).norm() < 1e-9 * (1.0 + j_perp.norm())) << k;
  }
}

// Flat output of a smooth test trajectory at time t.
FlatOutput Lissajous(double t) {
  FlatOutput y;
  y.a_W = Eigen::Vector3d(-4 * std::sin(2 * t), -3 * std::cos(3 * t), -2 * std::sin(t));
  y.j_W = Eigen::Vector3d(-8 * std::cos(2 * t), 9 * std::sin(3 * t), -2 * std::cos(t));
  y.yaw_rad = 0.7 * std::sin(t);
  y.yaw_rate_rad_s = 0.7 * std::cos(t);
  return y;
}

TEST(FlatnessTest, BodyRatesMatchTheAttitudeDerivative) {
  const double m = 1.5, h = 1e-6;
  for (double t = 0.0; t < 6.0; t += 0.37) {
    const FlatState x = StateFromFlat(Lissajous(t), m);
    const Eigen::Quaterniond q0 = StateFromFlat(Lissajous(t - h), m).q_WB;
    const Eigen::Quaterniond q1 = StateFromFlat(Lissajous(t + h), m).q_WB;
    // w_B = 2 q* dq/dt, by central differences.
    const Eigen::Vector4d dq = (q1.coeffs() - q0.coeffs()) / (2 * h);
    const Eigen::Quaterniond qdot(dq(3), dq(0), dq(1), dq(2));
    const Eigen::Vector3d w_num = 2.0 * (x.q_WB.conjugate() * qdot).vec();
    EXPECT_TRUE((w_num - x.w_B).norm() < 1e-6)
        << "t " << t << ": " << w_num.transpose() << " vs " << x.w_B.transpose();
  }
}

TEST(FlatnessTest, HoverIsLevelAtTheWeight) {
  FlatOutput y;
  y.yaw_rad = 0.5;
  const FlatState x = StateFromFlat(y, 0.26);
  EXPECT_NEAR(x.thrust_n, 0.26 * physics::kGravity, 1e-12);
  EXPECT_TRUE(
      x.q_WB.isApprox(Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())), 1e-12));
  EXPECT_NEAR(YawOf(x.q_WB), 0.5, 1e-12);
}

TEST(FlatnessTest, FreeFallKeepsTheFallbackAttitude) {
  FlatOutput y;
  y.a_W = Eigen::Vector3d(0, 0, -physics::kGravity);
  const Eigen::Quaterniond fallback(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  const FlatState x = StateFromFlat(y, 1.0, fallback);
  EXPECT_TRUE(x.free_fall);
  EXPECT_EQ(x.thrust_n, 0.0);
  EXPECT_TRUE(x.q_WB.isApprox(fallback));
  EXPECT_EQ(x.w_B, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace swarm::control
