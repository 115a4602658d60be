// Battery curve, wind (profile, Dryden statistics, gusts) and terrain.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "swarm/physics/battery.hpp"
#include "swarm/physics/sensors.hpp"
#include "swarm/physics/terrain.hpp"
#include "swarm/physics/wind.hpp"

namespace swarm::physics {
namespace {

TEST(BatteryCurveTest, VoltageAtTheBreaksAndEnds) {
  EXPECT_NEAR(CellVoltage(0.0), 4.2, 1e-12);
  EXPECT_NEAR(CellVoltage(0.2), 3.70, 1e-4);
  EXPECT_NEAR(CellVoltage(0.7), 3.60, 1e-4);
  EXPECT_NEAR(CellVoltage(1.0), 1.236, 1e-9);
  // Continuous at both breaks (the corrected if / else-if chain), to the 12 uV that the
  // printed coefficients' five significant digits allow.
  for (double b : {0.2, 0.7}) {
    EXPECT_NEAR(CellVoltage(b - 1e-9), CellVoltage(b + 1e-9), 2e-5) << b;
  }
  // Monotone: a battery never recovers by discharging.
  for (double d = 0.0; d < 1.0; d += 0.001) EXPECT_GE(CellVoltage(d), CellVoltage(d + 0.001));
  EXPECT_DOUBLE_EQ(CellVoltage(-1.0), CellVoltage(0.0));
  EXPECT_DOUBLE_EQ(CellVoltage(2.0), CellVoltage(1.0));
}

TEST(BatteryCurveTest, DrainAndSag) {
  BatteryParams p;
  p.cells = 3;
  p.capacity_ah = 2.0;
  p.internal_resistance_ohm = 0.05;
  BatteryState s;
  Drain(p, 10.0, 360.0, 1.0, &s);  // 10 A for 6 min = 1 Ah
  EXPECT_NEAR(s.Dic(p), 0.5, 1e-12);
  EXPECT_NEAR(s.Soc(p), 0.5, 1e-12);
  EXPECT_NEAR(PackVoltage(p, s, 0.0), 3 * (-0.2 * 0.5 + 3.74), 1e-12);
  EXPECT_NEAR(PackVoltage(p, s, 10.0), PackVoltage(p, s, 0.0) - 0.5, 1e-12);
  Drain(p, 10.0, 3600.0, 1.0, &s);
  EXPECT_TRUE(s.Empty(p));
  p.ideal = true;
  EXPECT_DOUBLE_EQ(PackVoltage(p, s, 50.0), 12.6);
}

TEST(WindTest, LogProfile) {
  WindParams p;
  p.speed_20ft_m_s = 5.0;
  p.from_direction_deg = 270.0;  // from the west: blows toward +x (east)
  WindModel w(p, 1);
  const Eigen::Vector3d at20ft = w.MeanAt(6.096);
  EXPECT_NEAR(at20ft.x(), 5.0, 1e-9);
  EXPECT_NEAR(at20ft.y(), 0.0, 1e-9);
  EXPECT_GT(w.MeanAt(100.0).x(), w.MeanAt(10.0).x());
  EXPECT_EQ(w.MeanAt(0.1), Eigen::Vector3d::Zero());  // below the roughness length
  p.from_direction_deg = 0.0;                         // from the north: toward -y
  EXPECT_NEAR(WindModel(p, 1).MeanAt(6.096).y(), -5.0, 1e-9);
}

TEST(WindTest, GustWindows) {
  WindParams p;
  p.gusts = {{20.0, 5.0, 1.0}, {30.0, 5.0, -1.0}};
  WindModel w(p, 1);
  EXPECT_EQ(w.GustAt(19.99), Eigen::Vector3d::Zero());
  EXPECT_EQ(w.GustAt(20.0), Eigen::Vector3d(1, 0, 0));  // calm: along x
  EXPECT_EQ(w.GustAt(32.0), Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(w.GustAt(25.0), Eigen::Vector3d::Zero());
}

TEST(WindTest, DrydenScalesFromTheStandard) {
  // 50 m = 164.04 ft, W20 = 10 m/s.
  const DrydenScales s = DrydenAt(50.0, 10.0);
  const double h = 50.0 / 0.3048;
  const double k = 0.177 + 0.000823 * h;
  EXPECT_NEAR(s.length_w_m, 50.0, 1e-9);
  EXPECT_NEAR(s.length_u_m, h / std::pow(k, 1.2) * 0.3048, 1e-9);
  EXPECT_NEAR(s.sigma_w_m_s, 1.0, 1e-12);
  EXPECT_NEAR(s.sigma_u_m_s, 1.0 / std::pow(k, 0.4), 1e-12);
  // Clamped below 10 ft.
  EXPECT_NEAR(DrydenAt(0.5, 10.0).length_w_m, 10 * 0.3048, 1e-9);
}

// Autocorrelation of x at integer lag.
double AutoCorrelation(const std::vector<double>& x, size_t lag) {
  double s = 0.0, v = 0.0;
  for (size_t i = 0; i + lag < x.size(); ++i) s += x[i] * x[i + lag];
  for (double a : x) v += a * a;
  return (s / static_cast<double>(x.size() - lag)) / (v / static_cast<double>(x.size()));
}

TEST(WindTest, DrydenVarianceAndCorrelationMatchTheStandard) {
  // Given a long seeded run at 50 m in a 10 m/s wind
  WindParams p;
  p.speed_20ft_m_s = 10.0;
  p.turbulence = true;
  WindModel wind(p, 2024);
  const double h = 50.0, dt = 0.05;
  const double V = wind.MeanAt(h).norm();
  const DrydenScales s = DrydenAt(h, p.speed_20ft_m_s);
  std::vector<double> u, w;
  const int n = 1200000;  // 60 000 s: thousands of correlation times
  u.reserve(n);
  w.reserve(n);
  for (int k = 0; k < n; ++k) {
    wind.Step(k * dt, dt, h, Eigen::Vector3d::Zero());
    u.push_back(wind.turbulence_uvw().x());
    w.push_back(wind.turbulence_uvw().z());
  }
  auto stddev = [](const std::vector<double>& x) {
    double m = 0, q = 0;
    for (double a : x) m += a;
    m /= static_cast<double>(x.size());
    for (double a : x) q += (a - m) * (a - m);
    return std::sqrt(q / static_cast<double>(x.size()));
  };
  // Then the standard deviations are the standard's within 10 %
  EXPECT_NEAR(stddev(u), s.sigma_u_m_s, 0.1 * s.sigma_u_m_s);
  EXPECT_NEAR(stddev(w), s.sigma_w_m_s, 0.1 * s.sigma_w_m_s);
  // And the correlation lengths too: u's autocorrelation exp(-x / L_u) falls to 1/e at L_u;
  // w's (1 - x / (2 L_w)) exp(-x / L_w) crosses zero at 2 L_w (x = V * lag).
  size_t lag = 1;
  while (AutoCorrelation(u, lag) > std::exp(-1.0)) ++lag;
  EXPECT_NEAR(V * static_cast<double>(lag) * dt, s.length_u_m, 0.1 * s.length_u_m);
  lag = 1;
  while (AutoCorrelation(w, lag) > 0.0) ++lag;
  EXPECT_NEAR(V * static_cast<double>(lag) * dt, 2.0 * s.length_w_m, 0.1 * 2.0 * s.length_w_m);
}

TEST(WindTest, TurbulenceKeepsItsIntensityWhenTheCorrelationTimeGrows) {
  // Given vehicles that hover at 1.5 m, then sink to 0.1 m (below the roughness length: no
  // mean wind, the airspeed floor): the correlation time L / V grows from 7 s to 46 s.
  WindParams p;
  p.speed_20ft_m_s = 6.0;
  p.from_direction_deg = 240.0;
  p.turbulence = true;
  const double dt = 0.01;
  const DrydenScales ground = DrydenAt(0.1, p.speed_20ft_m_s);
  double sum_sq = 0.0;
  int samples = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    WindModel wind(p, seed);
    int k = 0;
    for (; k < 3000; ++k) wind.Step(k * dt, dt, 1.5, Eigen::Vector3d::Zero());
    for (int j = 0; j < 3000; ++j, ++k) {
      wind.Step(k * dt, dt, 0.1, Eigen::Vector3d::Zero());
      sum_sq += wind.turbulence_uvw().head<2>().squaredNorm();
      ++samples;
    }
  }
  // Then the horizontal turbulence there has the standard's intensity, not more (it once came
  // out several times stronger: the filters' state kept the variance of the shorter time)
  const double rms = std::sqrt(sum_sq / samples);
  const double expected = std::hypot(ground.sigma_u_m_s, ground.sigma_v_m_s);
  EXPECT_LT(rms, 1.3 * expected) << "rms " << rms << " m/s";
  EXPECT_GT(rms, 0.5 * expected) << "rms " << rms << " m/s";
}

TEST(WindTest, CalmAirHasNoTurbulence) {
  WindParams p;
  p.turbulence = true;  // but W20 = 0: sigma = 0.1 W20 = 0
  WindModel w(p, 3);
  EXPECT_EQ(w.Step(0.0, 0.01, 50.0, Eigen::Vector3d(3, 0, 0)), Eigen::Vector3d::Zero());
}

TEST(TerrainTest, HeightAndGradientAgainstFiniteDifferences) {
  const Terrain t({{Eigen::Vector2d(300, 700), 100.0, 120.0, 80.0},
                   {Eigen::Vector2d(700, 300), 60.0, 90.0, 150.0}});
  EXPECT_NEAR(t.Height(Eigen::Vector2d(300, 700)), 100.0, 0.01);
  EXPECT_NEAR(t.Height(Eigen::Vector2d(5000, 5000)), 0.0, 1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0.0, 1000.0);
  const double h = 1e-4;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector2d p(pos(rng), pos(rng));
    const Eigen::Vector2d g = t.Gradient(p);
    const double gx =
        (t.Height(p + Eigen::Vector2d(h, 0)) - t.Height(p - Eigen::Vector2d(h, 0))) / (2 * h);
    const double gy =
        (t.Height(p + Eigen::Vector2d(0, h)) - t.Height(p - Eigen::Vector2d(0, h))) / (2 * h);
    EXPECT_NEAR(g.x(), gx, 1e-6);
    EXPECT_NEAR(g.y(), gy, 1e-6);
    EXPECT_NEAR(t.Normal(p).norm(), 1.0, 1e-12);
  }
  EXPECT_NEAR(t.MaxHeight(), 100.0, 0.01);
  EXPECT_EQ(Terrain().Height(Eigen::Vector2d(1, 2)), 0.0);
}

}  // namespace
}  // namespace swarm::physics

namespace swarm::physics {
namespace {

TEST(SensorTest, NoiseLevelsAndTheFaultMultiplier) {
  NavigationNoise n;
  n.position_m = 0.5;
  n.angular_rate_rad_s = 0.01;
  RigidBodyState truth;
  truth.p_W = Eigen::Vector3d(10, 20, 30);
  truth.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  for (double k : {1.0, 3.0}) {
    NavigationSensors s(n, 5);
    double sum_sq_p = 0.0, sum_sq_w = 0.0, sum_angle = 0.0;
    const int count = 20000;
    for (int i = 0; i < count; ++i) {
      const NavigationMeasurement m = s.Measure(truth, k);
      sum_sq_p += (m.p_W - truth.p_W).squaredNorm();
      sum_sq_w += (m.w_B - truth.w_B).squaredNorm();
      sum_angle += m.q_WB.angularDistance(truth.q_WB);
    }
    EXPECT_NEAR(std::sqrt(sum_sq_p / (3.0 * count)), k * 0.5, 0.02 * k * 0.5);
    EXPECT_NEAR(std::sqrt(sum_sq_w / (3.0 * count)), k * 0.01, 0.02 * k * 0.01);
    // Mean angle of a 3-D Gaussian rotation vector: sigma * sqrt(8 / pi).
    EXPECT_NEAR(sum_angle / count, k * n.attitude_rad * std::sqrt(8.0 / M_PI),
                0.03 * k * n.attitude_rad * std::sqrt(8.0 / M_PI));
  }
  NavigationSensors quiet(n, 5);
  const NavigationMeasurement m = quiet.Measure(truth, 0.0);
  EXPECT_EQ(m.p_W, truth.p_W);  // a zero multiplier silences the noise
}

}  // namespace
}  // namespace swarm::physics
