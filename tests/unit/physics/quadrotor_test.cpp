// The full quadrotor: hover equilibrium, motor dynamics, battery endurance, failed-motor torque
// signs, ground contact, determinism.
#include "swarm/physics/quadrotor.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "hover_helper.hpp"
#include "swarm/physics/wind.hpp"

namespace swarm::physics {
namespace {

const ActiveFaults kNoFaults;
const Eigen::Vector3d kCalm = Eigen::Vector3d::Zero();

Quadrotor Hovering(const Airframe& a, double height_m) {
  Quadrotor q(a, nullptr, QuadrotorOptions{});
  q.Reset(Eigen::Vector3d(0, 0, height_m), 0.0);
  q.TrimHover();
  return q;
}

TEST(AirframeTest, ShippedAirframesAreValid) {
  for (const Airframe& a : {ThesisAirframe(), Sar15Airframe()}) {
    std::string error;
    EXPECT_TRUE(a.IsValid(&error)) << error;
  }
  Airframe bad = ThesisAirframe();
  bad.mass_kg = 5.0;  // far too heavy for its motors
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_EQ(error, "thesis: cannot lift itself with margin (thrust/weight < 1.2)");
  Airframe out;
  EXPECT_TRUE(AirframeByName("sar_1_5kg", &out));
  EXPECT_EQ(out.name, "sar_1_5kg");
  EXPECT_FALSE(AirframeByName("blimp", &out));
}

TEST(AirframeTest, ThesisAirframeReadsTableA1) {
  const Airframe a = ThesisAirframe();
  EXPECT_DOUBLE_EQ(a.mass_kg, 0.26);
  EXPECT_DOUBLE_EQ(a.arm_m, 0.125);
  // k_T = 0.001 per (w / 60)^2: hover at 60 times the thesis' 25.25 "rad/s".
  EXPECT_NEAR(a.HoverRotorSpeed(), 60.0 * std::sqrt(0.26 * kGravity / 0.004), 1e-9);
}

TEST(MixerTest, AllocationInvertsTheWrench) {
  const Airframe a = ThesisAirframe();
  const Mixer mixer(a);
  const Eigen::Vector4d f(0.7, 0.6, 0.65, 0.62);
  const Eigen::Vector4d w = mixer.Wrench(f);
  EXPECT_NEAR(w(0), f.sum(), 1e-12);
  EXPECT_TRUE(mixer.Allocate(w, 10.0).isApprox(f, 1e-12));
  // More thrust on the left pair (M2, M3) rolls positive about +x (right side down).
  EXPECT_GT(mixer.Wrench(Eigen::Vector4d(0.6, 0.7, 0.7, 0.6))(1), 0.0);
  // More thrust at the front (M1, M3) pitches the nose up: negative about +y (left).
  EXPECT_LT(mixer.Wrench(Eigen::Vector4d(0.7, 0.6, 0.7, 0.6))(2), 0.0);
  // Faster CCW rotors (M1, M2) yaw the body clockwise: negative about +z.
  EXPECT_LT(mixer.Wrench(Eigen::Vector4d(0.7, 0.7, 0.6, 0.6))(3), 0.0);
}

TEST(MixerTest, PwmFollowsEq252) {
  // Throttle only: every ESC gets the same pulse.
  for (double p : PwmFromCommands(0.5, 0, 0, 0)) EXPECT_DOUBLE_EQ(p, 1500.0);
  EXPECT_DOUBLE_EQ(PwmFromCommands(0.0, 1, 1, 1)[0], 1000.0);  // idle, whatever the attitude
  // A positive roll command speeds up the left rotors (M2, M3) and slows the right ones.
  const auto roll = PwmFromCommands(0.5, 0.2, 0, 0);
  EXPECT_GT(roll[1], 1500.0);
  EXPECT_GT(roll[2], 1500.0);
  EXPECT_LT(roll[0], 1500.0);
  EXPECT_LT(roll[3], 1500.0);
  EXPECT_DOUBLE_EQ(DutyFromPwm(1000.0), 0.0);
  EXPECT_DOUBLE_EQ(DutyFromPwm(2500.0), 1.0);
  EXPECT_DOUBLE_EQ(DutyFromPwm(PwmFromDuty(0.37)), 0.37);
}

TEST(QuadrotorTest, HoverThrustEqualsWeightAndHoldsWithin1mm) {
  // Given the rotors at the computed hover speed (ideal actuators)
  const Airframe a = ThesisAirframe();
  Quadrotor q = Hovering(a, 10.0);
  const double w = a.HoverRotorSpeed();
  // Then the thrust equals the weight
  EXPECT_NEAR(4.0 * a.k_thrust_n_s2 * w * w, a.mass_kg * kGravity, 1e-12);
  // And 10 s open loop drifts less than 1 mm
  for (int k = 0; k < 10000; ++k) q.StepRotorSpeeds({w, w, w, w}, kCalm, kNoFaults);
  EXPECT_LE((q.state().body.p_W - Eigen::Vector3d(0, 0, 10)).norm(), 1e-3);
  EXPECT_FALSE(q.state().landed);
}

TEST(QuadrotorTest, HoverThroughTheEscsHoldsWithin1mm) {
  // Given an ideal battery and the ESC duty computed for hover
  Airframe a = Sar15Airframe();
  a.battery.ideal = true;
  Quadrotor q = Hovering(a, 10.0);
  const double pwm = PwmFromDuty(q.HoverDuty());
  for (int k = 0; k < 10000; ++k) q.StepPwm({pwm, pwm, pwm, pwm}, kCalm, kNoFaults);
  EXPECT_LE((q.state().body.p_W - Eigen::Vector3d(0, 0, 10)).norm(), 1e-3);
}

TEST(QuadrotorTest, MotorStepReaches63PercentAtItsTimeConstant) {
  const Airframe a = ThesisAirframe();
  const double w0 = a.HoverRotorSpeed();
  const double v0 = VoltageForSpeed(a.motor, a.k_drag_nm_s2, w0);
  const double v1 = v0 * 1.02;  // a small step keeps the response close to linear
  const double w_final = SteadyState(a.motor, a.k_drag_nm_s2, v1).speed_rad_s;
  const double tau = SpeedTimeConstant(a.motor, a.k_drag_nm_s2, 0.5 * (w0 + w_final));
  MotorState s = SteadyState(a.motor, a.k_drag_nm_s2, v0);
  double t = 0.0;
  const double dt = 1e-4;
  while (s.speed_rad_s < w0 + 0.632 * (w_final - w0) && t < 1.0) {
    StepMotor(a.motor, a.k_drag_nm_s2, v1, dt, 1, &s);
    t += dt;
  }
  EXPECT_NEAR(t, tau, 0.1 * tau) << "tau " << tau;
  EXPECT_GT(tau, 0.005);  // tens of ms: a real motor, not an ideal actuator
  EXPECT_LT(tau, 0.1);
}

TEST(QuadrotorTest, ThrustSagsAsTheBatteryDrains) {
  const Airframe a = ThesisAirframe();
  const double full =
      SteadyState(a.motor, a.k_drag_nm_s2, PackVoltage(a.battery, {}, 0.0)).speed_rad_s;
  BatteryState half;
  half.discharged_ah = 0.5 * a.battery.capacity_ah;
  const double later =
      SteadyState(a.motor, a.k_drag_nm_s2, PackVoltage(a.battery, half, 0.0)).speed_rad_s;
  EXPECT_LT(later, 0.95 * full);
}

TEST(BatteryTest, ThesisAirframeHoversAbout1020s) {
  Quadrotor q = Hovering(ThesisAirframe(), 5.0);
  const double held_s = testing::HoverUntilEmpty(&q, 5.0, 3000.0);
  EXPECT_NEAR(held_s, 1020.0, 30.0);
  std::cout << "[ figure ] thesis airframe hovered " << held_s << " s\n";
}

TEST(BatteryTest, SarAirframeHovers20To30Minutes) {
  Quadrotor q = Hovering(Sar15Airframe(), 5.0);
  const double held_s = testing::HoverUntilEmpty(&q, 5.0, 4000.0);
  EXPECT_GE(held_s, 20 * 60.0);
  EXPECT_LE(held_s, 30 * 60.0);
  std::cout << "[ figure ] sar_1_5kg airframe hovered " << held_s / 60.0 << " min\n";
}

TEST(BatteryTest, AHoverEndsWhereThePackNoLongerGivesTheThrust) {
  // The pack's voltage falls steeply under 20 % charge (thesis algorithm 2.1): a hover gives
  // out well before the pack is empty, where SocFloorForThrust(1.0) says.
  for (const Airframe& a : {ThesisAirframe(), Sar15Airframe()}) {
    Quadrotor q = Hovering(a, 5.0);
    const double held_s = testing::HoverUntilEmpty(&q, 5.0, 4000.0);
    EXPECT_NEAR(HoverEnduranceS(a) / held_s, 1.0, 0.08) << a.name;
    const double left = q.state().battery.Soc(a.battery);
    EXPECT_NEAR(left, SocFloorForThrust(a, 1.0), 0.01) << a.name;
    EXPECT_GT(left, 0.02) << a.name;
    EXPECT_GT(SocFloorForThrust(a, 1.5), SocFloorForThrust(a, 1.2)) << a.name;
    EXPECT_GT(SocFloorForThrust(a, 1.2), SocFloorForThrust(a, 1.0)) << a.name;
    std::cout << "[ figure ] " << a.name << " hover gave out at " << 100.0 * left << " %\n";
  }
}

TEST(QuadrotorTest, FailedMotorTorqueSigns) {
  // Cutting M1 (front-right, CCW) at hover loses thrust at the front and on the right and
  // the clockwise reaction of a CCW rotor: the body rolls right (+x), pitches nose down (+y)
  // and yaws counter-clockwise (+z).
  Quadrotor q = Hovering(ThesisAirframe(), 10.0);
  ActiveFaults cut;
  cut.thrust_scale[0] = 0.0;
  const double pwm = PwmFromDuty(q.HoverDuty());
  for (int k = 0; k < 20; ++k) q.StepPwm({pwm, pwm, pwm, pwm}, kCalm, cut);
  const Eigen::Vector3d w = q.state().body.w_B;
  EXPECT_GT(w.x(), 0.0);
  EXPECT_GT(w.y(), 0.0);
  EXPECT_GT(w.z(), 0.0);
  // Equal roll and pitch (symmetric inertia, 45-degree arm) but for the rotors' gyroscopic
  // coupling with the yaw rate.
  EXPECT_NEAR(w.x(), w.y(), 0.01 * w.x());
  EXPECT_EQ(q.state().rotor_thrust_n(0), 0.0);
}

TEST(QuadrotorTest, FaultWindowsCombine) {
  std::vector<FaultWindow> w = {{FaultWindow::Kind::kMotorThrust, 0, 0.0, 15.0, 3.0},
                                {FaultWindow::Kind::kBatteryDrain, 0, 2.0, 0.0, 0.0}};
  EXPECT_DOUBLE_EQ(FaultsAt(w, 14.9).thrust_scale[0], 1.0);
  EXPECT_DOUBLE_EQ(FaultsAt(w, 15.0).thrust_scale[0], 0.0);
  EXPECT_DOUBLE_EQ(FaultsAt(w, 18.0).thrust_scale[0], 1.0);
  EXPECT_DOUBLE_EQ(FaultsAt(w, 1000.0).battery_drain, 2.0);  // no end
  std::string error;
  EXPECT_FALSE((FaultWindow{FaultWindow::Kind::kMotorThrust, 4, 0.0, 0.0, 1.0}).IsValid(&error));
}

TEST(QuadrotorTest, BatteryDrainFaultDrainsFaster) {
  Quadrotor normal = Hovering(ThesisAirframe(), 5.0);
  Quadrotor leaky = Hovering(ThesisAirframe(), 5.0);
  ActiveFaults drain;
  drain.battery_drain = 3.0;
  const double pwm = PwmFromDuty(normal.HoverDuty());
  for (int k = 0; k < 1000; ++k) {
    normal.StepPwm({pwm, pwm, pwm, pwm}, kCalm, kNoFaults);
    leaky.StepPwm({pwm, pwm, pwm, pwm}, kCalm, drain);
  }
  EXPECT_NEAR(leaky.state().battery.discharged_ah / normal.state().battery.discharged_ah, 3.0,
              0.01);
}

TEST(QuadrotorTest, FreeFallThenTouchdownIsACrash) {
  Airframe a = ThesisAirframe();
  a.body_drag_area_m2 = 0.0;
  Quadrotor q(a, nullptr, QuadrotorOptions{});
  q.Reset(Eigen::Vector3d(0, 0, 20), 0.0);
  double t = 0.0;
  while (!q.state().landed && t < 10.0) {
    q.StepPwm({1000, 1000, 1000, 1000}, kCalm, kNoFaults);
    t += 0.001;
  }
  // Free fall from 20 m: touchdown after sqrt(2 h / g) at sqrt(2 g h).
  EXPECT_NEAR(t, std::sqrt(2.0 * 20.0 / kGravity), 2e-3);
  EXPECT_NEAR(q.state().touchdown_speed_m_s, std::sqrt(2.0 * kGravity * 20.0), 0.02);
  EXPECT_TRUE(q.state().crashed);
  EXPECT_DOUBLE_EQ(q.state().body.p_W.z(), 0.0);  // nothing falls through the ground
}

TEST(QuadrotorTest, GentleDescentIsALandingOnTerrain) {
  const Terrain terrain({{Eigen::Vector2d(0, 0), 30.0, 50.0, 50.0}});
  Quadrotor q(ThesisAirframe(), &terrain, QuadrotorOptions{});
  q.Reset(Eigen::Vector3d(5, 5, 40), 0.0);
  q.TrimHover();
  const double ground = terrain.Height(Eigen::Vector2d(5, 5));
  // Descend at about 0.5 m/s: slightly less than hover duty, held by a vertical-speed loop.
  for (int k = 0; k < 60000 && !q.state().landed; ++k) {
    const double vz = q.state().body.v_W.z();
    const double duty = q.HoverDuty() + 0.05 * (-0.5 - vz);
    const double pwm = PwmFromDuty(duty);
    q.StepPwm({pwm, pwm, pwm, pwm}, kCalm, kNoFaults);
  }
  ASSERT_TRUE(q.state().landed);
  EXPECT_FALSE(q.state().crashed);
  EXPECT_LT(q.state().touchdown_speed_m_s, 1.0);
  EXPECT_NEAR(q.state().body.p_W.z(), ground, 1e-9);
  // And it stays where it landed at idle, even in a strong wind.
  const Eigen::Vector3d landed_at = q.state().body.p_W;
  for (int k = 0; k < 1000; ++k) {
    q.StepPwm({1000, 1000, 1000, 1000}, Eigen::Vector3d(15, -10, 0), kNoFaults);
  }
  EXPECT_TRUE(q.state().landed);
  EXPECT_EQ(q.state().body.p_W, landed_at);
}

TEST(QuadrotorTest, StartsOnTheGroundAndTakesOff) {
  Quadrotor q(ThesisAirframe(), nullptr, QuadrotorOptions{});
  q.Reset(Eigen::Vector3d(0, 0, -3), 0.0);  // below the ground: placed on it
  EXPECT_TRUE(q.state().landed);
  EXPECT_DOUBLE_EQ(q.state().body.p_W.z(), 0.0);
  for (int k = 0; k < 2000; ++k) q.StepPwm({1700, 1700, 1700, 1700}, kCalm, kNoFaults);
  EXPECT_FALSE(q.state().landed);
  EXPECT_GT(q.state().body.p_W.z(), 0.5);
  EXPECT_FALSE(q.state().crashed);
}

TEST(QuadrotorTest, WindPushesAHoveringVehicleDownwind) {
  Quadrotor q = Hovering(ThesisAirframe(), 10.0);
  const double w = q.airframe().HoverRotorSpeed();
  for (int k = 0; k < 2000; ++k) {
    q.StepRotorSpeeds({w, w, w, w}, Eigen::Vector3d(5, 0, 0), kNoFaults);
  }
  EXPECT_GT(q.state().body.v_W.x(), 0.1);
  EXPECT_NEAR(q.state().body.v_W.y(), 0.0, 1e-12);
}

std::vector<Eigen::Vector3d> Trajectory(std::uint64_t seed) {
  WindParams wp;
  wp.speed_20ft_m_s = 6.0;
  wp.turbulence = true;
  WindModel wind(wp, seed);
  Quadrotor q = Hovering(ThesisAirframe(), 20.0);
  const double pwm = PwmFromDuty(q.HoverDuty());
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < 3000; ++k) {
    const auto& s = q.state();
    const Eigen::Vector3d wv = wind.Step(s.time_s, 1e-3, s.body.p_W.z(), s.body.v_W);
    q.StepPwm({pwm, pwm, pwm + 5, pwm}, wv, kNoFaults);
    out.push_back(q.state().body.p_W);
  }
  return out;
}

TEST(QuadrotorTest, IdenticalSeedsGiveBitIdenticalTrajectories) {
  const auto a = Trajectory(99);
  const auto b = Trajectory(99);
  const auto c = Trajectory(100);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].x(), b[k].x());
    ASSERT_EQ(a[k].y(), b[k].y());
    ASSERT_EQ(a[k].z(), b[k].z());
  }
  EXPECT_NE(a.back(), c.back());  // and the seed matters
}

}  // namespace
}  // namespace swarm::physics
