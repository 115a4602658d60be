// The energy to get home.
#include "swarm/brain/energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "swarm/physics/battery.hpp"

namespace swarm::brain {
namespace {

constexpr double kNominalCellV = 3.7;
constexpr int kDischargeSteps = 40;  // the way home followed down the cell curve

// The drain at a charge relative to that at the nominal voltage: the same power draws more
// current from an emptier pack.
double SagFactor(double soc) {
  return kNominalCellV / std::max(1.0, physics::CellVoltage(1.0 - soc));
}

}  // namespace

double FastestGroundSpeed(const Eigen::Vector2d& u,
                          const Eigen::Vector2d& wind_W,
                          double top_airspeed_m_s) {
  const double along = u.dot(wind_W);
  const double room = top_airspeed_m_s * top_airspeed_m_s - wind_W.squaredNorm() + along * along;
  return room > 0.0 ? std::max(0.0, along + std::sqrt(room)) : 0.0;
}

double TopAirspeedIn(const physics::WindParams& wind,
                     double max_airspeed_m_s,
                     double height_agl_m) {
  if (!wind.turbulence) return max_airspeed_m_s;
  return max_airspeed_m_s - physics::DrydenAt(height_agl_m, wind.speed_20ft_m_s).sigma_u_m_s;
}

bool EnergyParams::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!(margin >= 0.0 && margin <= 5.0)) return fail("margin must be in [0, 5]");
  if (!(floor_soc >= 0.0 && floor_soc < 1.0)) return fail("floor_soc must be in [0, 1)");
  if (!(landing_allowance_s >= 0.0)) return fail("landing_allowance_s must not be negative");
  if (!(initial_drain_per_s > 0.0 && initial_drain_per_s < 1.0)) {
    return fail("initial_drain_per_s must be in (0, 1)");
  }
  if (!(learn_tau_s > 0.0)) return fail("learn_tau_s must be positive");
  return true;
}

EnergyReserve::EnergyReserve(const EnergyParams& params,
                             const physics::WindParams& forecast,
                             const physics::Airframe& airframe,
                             double cruise_m_s,
                             double climb_m_s,
                             double descent_m_s)
    : params_(params),
      wind_(forecast, 0),
      cruise_m_s_(cruise_m_s),
      climb_m_s_(climb_m_s),
      descent_m_s_(descent_m_s),
      max_airspeed_m_s_(physics::MaxLevelAirspeed(airframe)),
      drag_per_weight_(0.5 * airframe.air_density_kg_m3 * airframe.body_drag_coefficient *
                       airframe.body_drag_area_m2 / (airframe.mass_kg * physics::kGravity)),
      power_drain_per_s_(params.initial_drain_per_s) {
  std::string error;
  if (!params.IsValid(&error)) throw std::invalid_argument("energy: " + error);
  if (!(cruise_m_s > 0.0 && climb_m_s > 0.0 && descent_m_s > 0.0)) {
    throw std::invalid_argument("energy: speeds must be positive");
  }
  if (!airframe.IsValid(&error)) throw std::invalid_argument("energy: airframe: " + error);
}

double EnergyReserve::PowerAt(double airspeed_m_s) const {
  const double drag = drag_per_weight_ * airspeed_m_s * airspeed_m_s;
  return std::pow(1.0 + drag * drag, 0.75);  // (thrust / weight)^1.5
}

void EnergyReserve::Observe(double t, double soc, bool airborne) {
  if (!airborne || !std::isfinite(soc)) {
    last_soc_ = -1.0;
    return;
  }
  if (last_soc_ >= 0.0 && t > last_t_s_) {
    const double dt = t - last_t_s_;
    const double rate = (last_soc_ - soc) / dt;
    // Readings a second or more apart (the battery's steps are small), smoothed over tau.
    if (dt < 1.0) return;
    if (rate > 0.0) {
      const double a = std::min(1.0, dt / params_.learn_tau_s);
      const double power = rate / SagFactor(0.5 * (soc + last_soc_));
      power_drain_per_s_ = (1.0 - a) * power_drain_per_s_ + a * power;
    }
  }
  last_t_s_ = t;
  last_soc_ = soc;
}

double EnergyReserve::drain_per_s(double soc) const { return power_drain_per_s_ * SagFactor(soc); }

double EnergyReserve::FlightTimeS(const std::vector<Eigen::Vector3d>& points,
                                  double ground_m) const {
  double total = 0.0;
  for (size_t i = 1; i < points.size(); ++i) {
    const Eigen::Vector3d d = points[i] - points[i - 1];
    const double h = d.head<2>().norm();
    if (std::abs(d.z()) > 1e-9) total += d.z() > 0.0 ? d.z() / climb_m_s_ : -d.z() / descent_m_s_;
    if (h < 1e-9) continue;
    const Eigen::Vector2d u = d.head<2>() / h;
    const double height = std::max(1.0, 0.5 * (points[i].z() + points[i - 1].z()) - ground_m);
    const Eigen::Vector2d w = wind_.MeanAt(height).head<2>();
    // Guidance holds the ground speed at cruise where the top airspeed allows.
    const double fastest =
        FastestGroundSpeed(u, w, TopAirspeedIn(wind_.params(), max_airspeed_m_s_, height));
    if (fastest <= 1e-3) return std::numeric_limits<double>::infinity();
    const double v = std::min(cruise_m_s_, fastest);
    const double airspeed = (v * u - w).norm();
    const double mean = std::sqrt(cruise_m_s_ * cruise_m_s_ + w.squaredNorm());
    const double factor = PowerAt(airspeed) / PowerAt(mean);
    total += factor * h / v;
  }
  return total;
}

double EnergyReserve::SocFor(double flight_s, double soc_now) const {
  if (!std::isfinite(flight_s)) return std::numeric_limits<double>::infinity();
  const double dt =
      (flight_s + params_.landing_allowance_s) * (1.0 + params_.margin) / kDischargeSteps;
  double soc = soc_now;
  for (int k = 0; k < kDischargeSteps; ++k) {
    // Midpoint steps: the drain where the step's charge is half spent.
    const double mid = soc - 0.5 * dt * drain_per_s(soc);
    soc -= dt * drain_per_s(mid);
  }
  return params_.floor_soc + (soc_now - soc);
}

}  // namespace swarm::brain
