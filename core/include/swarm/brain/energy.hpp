// The energy to get home. Return-to-base is decided from the charge it takes to fly home from
// where the agent is, against the forecast wind, with a margin, not from a fixed fraction; and a
// rescuer is sent only on a task it can fly, deliver and come back from. The drain (state of
// charge per second of flight) is learnt in flight from the battery's own readings, as the power
// it stands for: the pack's voltage falls as it empties, so the same power draws more charge on
// the way home than it did in the search. Pure.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/physics/airframe.hpp"
#include "swarm/physics/wind.hpp"

namespace swarm::brain {

/// The fastest ground speed along the unit direction `u` at `top_airspeed_m_s` in the mean wind
/// `wind_W` (|g u - w| = A), 0 when it makes no way at all.
double FastestGroundSpeed(const Eigen::Vector2d& u,
                          const Eigen::Vector2d& wind_W,
                          double top_airspeed_m_s);
/// The top airspeed held at a height above ground in `wind`: in turbulence one standard
/// deviation of the along-wind gusts lower than `max_airspeed_m_s`, what sustained gusts leave.
double TopAirspeedIn(const physics::WindParams& wind, double max_airspeed_m_s, double height_agl_m);

struct EnergyParams {
  double margin = 0.2;  ///< the energy home is taken this much larger
  /// Left on landing (above the critical 0.05); the brain raises it to where the airframe's
  /// pack still gives 1.5 g (thesis airframe 12.3 %).
  double floor_soc = 0.07;
  double landing_allowance_s = 30.0;  ///< approach and landing at the base
  /// Before a measurement: 15 min of flight (at the nominal 3.7 V a cell).
  double initial_drain_per_s = 1.0 / 900.0;
  double learn_tau_s = 60.0;  ///< the measured drain's smoothing time
  bool IsValid(std::string* error) const;
};

class EnergyReserve {
 public:
  /// @param airframe its top level airspeed caps the ground speed into a wind (a leg it
  ///        cannot fly at all costs forever), its drag and weight price the airspeed
  /// @throws std::invalid_argument if params are not valid or the speeds not positive.
  EnergyReserve(const EnergyParams& params,
                const physics::WindParams& forecast,
                const physics::Airframe& airframe,
                double cruise_m_s,
                double climb_m_s,
                double descent_m_s);

  /// A battery reading at mission time t; only airborne readings teach the drain.
  void Observe(double t_s, double soc, bool airborne);
  /// The drain at a state of charge: the learnt power, at the cell voltage of that charge.
  double drain_per_s(double soc) const;

  /// Seconds of average flight (at the learnt drain) that the polyline through `points` costs:
  /// straight legs at cruise ground speed (or what the top airspeed leaves of it into the
  /// wind; in turbulence the top airspeed is taken one standard deviation of the along-wind
  /// gusts lower, what sustained gusts leave), each priced by the power its airspeed against
  /// the forecast wind at its height
  /// above `ground_m` takes (momentum theory: power as thrust^1.5, the thrust carrying the
  /// weight and the body drag), relative to that of the mean square airspeed v^2 + w^2 of
  /// flying every way through the wind; vertical legs at the climb or descent rate. Infinite
  /// when a leg cannot be flown at all.
  double FlightTimeS(const std::vector<Eigen::Vector3d>& points, double ground_m) const;
  /// The state of charge needed now, at `soc_now`, for `flight_s` of flight, the landing and
  /// the margin, to land with the floor left: the discharge is followed down the cell's curve.
  /// Above 1 when the pack would run flat first; infinite for an infinite flight.
  double SocFor(double flight_s, double soc_now) const;

 private:
  /// Power at an airspeed, relative to hover.
  double PowerAt(double airspeed_m_s) const;
  EnergyParams params_;
  physics::WindModel wind_;  // its mean profile only: the forecast
  double cruise_m_s_, climb_m_s_, descent_m_s_;
  double max_airspeed_m_s_;
  double drag_per_weight_;    // body drag over weight per (m/s)^2 of airspeed
  double power_drain_per_s_;  // the drain at the nominal cell voltage
  double last_t_s_ = 0.0, last_soc_ = -1.0;
};

}  // namespace swarm::brain
