// The flight controller flying the full quadrotor model: hover, step, circle, rates, landing.
#include "swarm/control/controller.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "fly.hpp"

namespace swarm::control {
namespace {

using testing::Fly;
using testing::Hold;

ControllerParams Params(ControlLaw law, const physics::Airframe& a) {
  ControllerParams p;
  p.law = law;
  p.lqr = DesignLqr(a);
  return p;
}

physics::Quadrotor HoveringAt(const physics::Airframe& a, const Eigen::Vector3d& p) {
  physics::Quadrotor q(a, nullptr, physics::QuadrotorOptions{});
  q.Reset(p, 0.0);
  q.TrimHover();
  return q;
}

class ControllerTest : public ::testing::TestWithParam<ControlLaw> {
 protected:
  physics::Airframe airframe_ = physics::ThesisAirframe();
};

TEST_P(ControllerTest, HoverStaysWithin1cm) {
  // Given the thesis airframe hovering at 10 m, battery draining, motors and ESCs modelled
  physics::Quadrotor q = HoveringAt(airframe_, {0, 0, 10});
  FlightController c(airframe_, Params(GetParam(), airframe_));
  // When it holds that point for 20 s at 200 Hz
  const auto f = Fly(&q, &c, 200.0, 20.0, [](double) { return Hold({0, 0, 10}); });
  // Then it never strays 1 cm
  EXPECT_TRUE(f.ok);
  EXPECT_LE(f.max_error_m, 0.01);
  EXPECT_FALSE(q.state().crashed);
}

TEST_P(ControllerTest, StepResponseSettlesWithoutBigOvershoot) {
  physics::Quadrotor q = HoveringAt(airframe_, {0, 0, 10});
  FlightController c(airframe_, Params(GetParam(), airframe_));
  const Eigen::Vector3d goal(1, 1, 11);
  double peak_overshoot = 0.0;
  Fly(
      &q, &c, 200.0, 8.0, [&](double) { return Hold(goal); }, 0.0,
      [&](const physics::QuadrotorState& s) {
        // Overshoot past the goal along the step direction.
        const Eigen::Vector3d dir = Eigen::Vector3d(1, 1, 1).normalized();
        peak_overshoot = std::max(peak_overshoot, (s.body.p_W - goal).dot(dir));
        return false;
      });
  const double step = std::sqrt(3.0);
  EXPECT_LE((q.state().body.p_W - goal).norm(), 0.05);
  EXPECT_LE(peak_overshoot, 0.25 * step);
  std::cout << "[ figure ] " << ToString(GetParam()) << " step overshoot "
            << 100.0 * peak_overshoot / step << " %\n";
}

TEST_P(ControllerTest, TracksTheThesisCircle) {
  // Thesis scenario 2a: a circle of 1 m diameter at 1 m altitude (here one lap per 10 s).
  const double r = 0.5, w = 2 * M_PI / 10.0;
  auto circle = [&](double t) {
    FlatOutput y;
    y.p_W = Eigen::Vector3d(r * std::cos(w * t), r * std::sin(w * t), 1.0);
    y.v_W = Eigen::Vector3d(-r * w * std::sin(w * t), r * w * std::cos(w * t), 0.0);
    y.a_W = Eigen::Vector3d(-r * w * w * std::cos(w * t), -r * w * w * std::sin(w * t), 0.0);
    y.j_W = Eigen::Vector3d(r * w * w * w * std::sin(w * t), -r * w * w * w * std::cos(w * t), 0);
    return y;
  };
  physics::Quadrotor q = HoveringAt(airframe_, {r, 0, 1});
  FlightController c(airframe_, Params(GetParam(), airframe_));
  const auto f = Fly(&q, &c, 200.0, 40.0, circle, 10.0);
  EXPECT_LE(f.max_error_m, 0.02);
  std::cout << "[ figure ] " << ToString(GetParam()) << " circle max error " << f.max_error_m
            << " m, IAE over 30 s " << f.iae_m_s << " m s\n";
}

TEST_P(ControllerTest, StableFrom100To1000Hz) {
  for (double rate : {100.0, 200.0, 500.0, 1000.0}) {
    physics::Quadrotor q = HoveringAt(airframe_, {0, 0, 10});
    FlightController c(airframe_, Params(GetParam(), airframe_));
    Fly(&q, &c, rate, 8.0, [](double) { return Hold({2, -1, 12}); });
    EXPECT_LE((q.state().body.p_W - Eigen::Vector3d(2, -1, 12)).norm(), 0.05) << rate << " Hz";
    const auto f = Fly(&q, &c, rate, 5.0, [](double) { return Hold({2, -1, 12}); });
    EXPECT_LE(f.max_error_m, 0.02) << rate << " Hz";
    EXPECT_LE(q.state().body.w_B.norm(), 0.05) << rate << " Hz";
  }
}

TEST_P(ControllerTest, EmergencyLandingTouchesDownGently) {
  physics::Quadrotor q = HoveringAt(airframe_, {3, 4, 10});
  FlightController c(airframe_, Params(GetParam(), airframe_));
  const Eigen::Vector2d hold(3, 4);
  Fly(
      &q, &c, 200.0, 60.0,
      [&](double) { return EmergencyLandingSetpoint(hold, q.state().body, 0.7, 0.0); }, 0.0,
      [](const physics::QuadrotorState& s) { return s.landed; });
  ASSERT_TRUE(q.state().landed);
  EXPECT_FALSE(q.state().crashed);
  EXPECT_LT(q.state().touchdown_speed_m_s, q.airframe().safe_touchdown_speed_m_s);
  EXPECT_LE((q.state().body.p_W.head<2>() - hold).norm(), 0.1);
}

TEST_P(ControllerTest, YawFollowsTheSetpoint) {
  physics::Quadrotor q = HoveringAt(airframe_, {0, 0, 10});
  FlightController c(airframe_, Params(GetParam(), airframe_));
  Fly(&q, &c, 200.0, 10.0, [](double) { return Hold({0, 0, 10}, 1.0); });
  EXPECT_NEAR(YawOf(q.state().body.q_WB), 1.0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Laws,
                         ControllerTest,
                         ::testing::Values(ControlLaw::kLqr, ControlLaw::kObs),
                         [](const auto& param_info) { return ToString(param_info.param); });

TEST(ControllerParamsTest, ValidationAndPresets) {
  const physics::Airframe a = physics::ThesisAirframe();
  ControllerParams p;
  std::string error;
  EXPECT_TRUE(p.IsValid(&error)) << error;
  p.obs = ThesisObsGains();
  EXPECT_TRUE(p.IsValid(&error)) << error;
  p.obs.position_c1.x() = -1.0;
  EXPECT_FALSE(p.IsValid(&error));
  p.law = ControlLaw::kLqr;
  p.lqr = ThesisLqrGains(a);
  EXPECT_TRUE(p.IsValid(&error)) << error;
  EXPECT_DOUBLE_EQ(p.lqr.position_kp.x(), 5.6 * physics::kGravity);
  EXPECT_DOUBLE_EQ(p.lqr.position_kp.z(), 3.16 / 0.26);
  p.lqr = LqrGains{};  // attitude gains zero: not a controller
  EXPECT_FALSE(p.IsValid(&error));
}

TEST(ControllerParamsTest, DesignedLqrGainsAreTheRiccatiOnes) {
  // Position axis with Q = diag(4, 1), R = 1: K = [2, sqrt(1 + 2 * 2)] for a double integrator.
  const LqrGains g = DesignLqr(physics::ThesisAirframe());
  EXPECT_NEAR(g.position_kp.x(), 2.0, 1e-9);
  EXPECT_NEAR(g.position_kd.x(), std::sqrt(5.0), 1e-9);
  EXPECT_GT(g.attitude_kq.x(), 0.0);
  EXPECT_GT(g.attitude_kw.x(), 0.0);
}

TEST(ControllerTest, RefusesANonFiniteEstimate) {
  const physics::Airframe a = physics::ThesisAirframe();
  FlightController c(a, ControllerParams{});
  physics::RigidBodyState s;
  s.p_W.x() = std::nan("");
  EXPECT_FALSE(c.Update(s, Hold({0, 0, 1}), 12.0, 0.005));
  for (double pwm : c.output().pwm_us) EXPECT_EQ(pwm, 1000.0);  // idle: fail safe
  s.p_W.x() = 0.0;
  EXPECT_FALSE(c.Update(s, Hold({0, 0, 1}), 0.0, 0.005));  // no battery voltage
  EXPECT_TRUE(c.Update(s, Hold({0, 0, 1}), 12.0, 0.005));
}

}  // namespace
}  // namespace swarm::control

namespace swarm::control {
namespace {

TEST(AttitudeErrorTest, TiltAndYawSeparately) {
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  EXPECT_LT(AttitudeError(id, id).norm(), 1e-15);
  // Pure yaw difference: only z, sin of half the angle.
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(AttitudeError(id, yaw).isApprox(Eigen::Vector3d(0, 0, std::sin(0.4)), 1e-12));
  // A small tilt agrees with the plain quaternion error to first order.
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.01, Eigen::Vector3d(1, 2, 0).normalized()));
  EXPECT_LT((AttitudeError(id, tilt) - (id.conjugate() * tilt).vec()).norm(), 1e-6);
  // With the yaw far off (a spinning vehicle), the tilt correction is the same as without.
  const Eigen::Quaterniond spun(Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d e = AttitudeError(spun, tilt);
  const Eigen::Vector3d tilt_only = AttitudeError(spun, spun * tilt);
  EXPECT_NEAR(e.head<2>().norm(), tilt_only.head<2>().norm(), 1e-9);
}

}  // namespace
}  // namespace swarm::control
