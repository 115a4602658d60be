// Mean wind profile, Dryden turbulence and gusts.
#include "swarm/physics/wind.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

namespace swarm::physics {
namespace {
constexpr double kFeet = 0.3048;
constexpr double kTwentyFeet_m = 20.0 * kFeet;
}  // namespace

DrydenScales DrydenAt(double height_agl_m, double w20_m_s) {
  const double h_ft = std::clamp(height_agl_m / kFeet, 10.0, 1000.0);
  const double k = 0.177 + 0.000823 * h_ft;
  DrydenScales s{};
  s.length_w_m = h_ft * kFeet;
  s.length_u_m = s.length_v_m = h_ft / std::pow(k, 1.2) * kFeet;
  s.sigma_w_m_s = 0.1 * w20_m_s;
  s.sigma_u_m_s = s.sigma_v_m_s = s.sigma_w_m_s / std::pow(k, 0.4);
  return s;
}

void DrydenFilter::Discretise(double dt, double T) {
  // Continuous realisation with unit-PSD white noise input.
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d B = Eigen::Vector2d::Zero();
  Eigen::RowVector2d C = Eigen::RowVector2d::Zero();
  if (second_order_) {
    // (1 + sqrt(3) T s) / (1 + T s)^2: x'' + (2/T) x' + x/T^2 = u/T^2, y = x + sqrt(3) T x'.
    A << 0.0, 1.0, -1.0 / (T * T), -2.0 / T;
    B << 0.0, 1.0 / (T * T);
    C << 1.0, std::sqrt(3.0) * T;
  } else {
    // 1 / (1 + T s), padded to two states (the second stays zero).
    A << -1.0 / T, 0.0, 0.0, -1.0;
    B << 1.0 / T, 0.0;
    C << 1.0, 0.0;
  }
  // Van Loan: exp([[-A, B B^T], [0, A^T]] dt) = [[., Ad^-1 Qd], [0, Ad^T]].
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.topLeftCorner<2, 2>() = -A * dt;
  M.topRightCorner<2, 2>() = B * B.transpose() * dt;
  M.bottomRightCorner<2, 2>() = A.transpose() * dt;
  const Eigen::Matrix4d E = M.exp();
  Ad_ = E.bottomRightCorner<2, 2>().transpose();
  Eigen::Matrix2d Qd = Ad_ * E.topRightCorner<2, 2>();
  Qd = 0.5 * (Qd + Qd.transpose());
  if (!second_order_) {
    Qd(0, 1) = Qd(1, 0) = Qd(1, 1) = 0.0;
    Ad_(1, 1) = 0.0;
  }
  // Stationary covariance: vec(P) = (I - Ad (x) Ad)^-1 vec(Qd).
  Eigen::Matrix4d K;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) K.block<2, 2>(2 * i, 2 * j) = Ad_(i, j) * Ad_;
  const Eigen::Vector4d vecQ(Qd(0, 0), Qd(1, 0), Qd(0, 1), Qd(1, 1));
  const Eigen::Vector4d vecP = (Eigen::Matrix4d::Identity() - K).partialPivLu().solve(vecQ);
  Eigen::Matrix2d P;
  P << vecP(0), vecP(2), vecP(1), vecP(3);
  C_ = C / std::sqrt((C * P * C.transpose())(0, 0));
  // The state keeps its place in the distribution when T moves: carried from the old
  // stationary covariance to the new one (x -> Lp_new Lp_old^-1 x). Kept as it was, a state
  // drawn for a short T would be read through the output row of a long one, amplified by up
  // to sqrt(T_new / T_old): several times the standard's intensity after a slow-down.
  Eigen::Matrix2d Lp = Eigen::Matrix2d::Zero();
  if (second_order_) {
    Lp = Eigen::LLT<Eigen::Matrix2d>(0.5 * (P + P.transpose())).matrixL();
  } else {
    Lp(0, 0) = std::sqrt(P(0, 0));
  }
  if (Lp_(0, 0) > 0.0) {
    if (second_order_) {
      x_ = Lp * Lp_.triangularView<Eigen::Lower>().solve(x_);
    } else {
      x_(0) *= Lp(0, 0) / Lp_(0, 0);
    }
  }
  Lp_ = Lp;
  Eigen::LLT<Eigen::Matrix2d> llt(Qd);
  Ld_ = second_order_
            ? Eigen::Matrix2d(llt.matrixL())
            : Eigen::Matrix2d((Eigen::Matrix2d() << std::sqrt(Qd(0, 0)), 0, 0, 0).finished());
  cached_dt_ = dt;
  cached_T_ = T;
}

double DrydenFilter::Step(double dt, double T, double sigma, std::mt19937_64* rng) {
  // Rediscretise only when the correlation time moved by more than 2 %: the airspeed changes
  // slowly and the matrix exponential is the expensive part.
  if (dt != cached_dt_ || std::abs(T - cached_T_) > 0.02 * cached_T_) Discretise(dt, T);
  const Eigen::Vector2d eta(normal_(*rng), second_order_ ? normal_(*rng) : 0.0);
  x_ = Ad_ * x_ + Ld_ * eta;
  return sigma * (C_ * x_)(0, 0);
}

WindModel::WindModel(const WindParams& params, std::uint64_t seed) : params_(params), rng_(seed) {
  // From-direction theta (clockwise from north): the wind blows toward theta + 180 deg, and a
  // heading theta is (sin theta, cos theta) in ENU.
  const double theta = params.from_direction_deg * M_PI / 180.0;
  toward_W_ = Eigen::Vector2d(-std::sin(theta), -std::cos(theta));
}

Eigen::Vector3d WindModel::MeanAt(double h) const {
  const double z0 = params_.roughness_length_m;
  if (params_.speed_20ft_m_s <= 0.0 || h <= z0) return Eigen::Vector3d::Zero();
  const double speed = params_.speed_20ft_m_s * std::log(h / z0) / std::log(kTwentyFeet_m / z0);
  return Eigen::Vector3d(toward_W_.x() * speed, toward_W_.y() * speed, 0.0);
}

Eigen::Vector3d WindModel::GustAt(double t) const {
  double a = 0.0;
  for (const auto& g : params_.gusts) {
    if (t >= g.start_s && t < g.start_s + g.duration_s) a += g.amplitude_m_s;
  }
  const Eigen::Vector2d dir = params_.speed_20ft_m_s > 0.0 ? toward_W_ : Eigen::Vector2d(1.0, 0.0);
  return Eigen::Vector3d(dir.x() * a, dir.y() * a, 0.0);
}

Eigen::Vector3d WindModel::Step(double t, double dt, double h, const Eigen::Vector3d& v_W) {
  const Eigen::Vector3d mean = MeanAt(h);
  Eigen::Vector3d total = mean + GustAt(t);
  if (!params_.turbulence || params_.speed_20ft_m_s <= 0.0) return total;
  // Counting steps (rather than adding up seconds) keeps the update interval the same double
  // every time, so the filters are not rediscretised for rounding noise.
  ++steps_since_update_;
  const double elapsed = steps_since_update_ * dt;
  if (elapsed >= params_.turbulence_period_s - 1e-12) {
    if (std::abs(h - scales_height_m_) > 0.01 * std::max(h, 1.0)) {
      scales_ = DrydenAt(h, params_.speed_20ft_m_s);
      scales_height_m_ = h;
    }
    const DrydenScales& s = scales_;
    const double V = std::max((v_W - mean).norm(), params_.min_airspeed_m_s);
    uvw_.x() = u_.Step(elapsed, s.length_u_m / V, s.sigma_u_m_s, &rng_);
    uvw_.y() = v_.Step(elapsed, s.length_v_m / V, s.sigma_v_m_s, &rng_);
    uvw_.z() = w_.Step(elapsed, s.length_w_m / V, s.sigma_w_m_s, &rng_);
    steps_since_update_ = 0;
  }
  const Eigen::Vector2d across(-toward_W_.y(), toward_W_.x());  // 90 deg left of the wind
  total.head<2>() += toward_W_ * uvw_.x() + across * uvw_.y();
  total.z() += uvw_.z();
  return total;
}

}  // namespace swarm::physics
