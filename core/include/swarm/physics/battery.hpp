// LiPo battery: thesis algorithm 2.1 (cell voltage as a piecewise function of the discharged
// fraction) with the printed nesting corrected to an if / else-if / else chain, driven by the
// current the motors and avionics actually draw.
#pragma once

#include <string>

namespace swarm::physics {

struct BatteryParams {
  int cells = 3;                          ///< in series
  double capacity_ah = 2.2;               ///< usable capacity, amp-hours
  double internal_resistance_ohm = 0.02;  ///< whole pack; voltage sags by R * I under load
  bool ideal = false;                     ///< true: constant full voltage, no drain (for tests)

  bool IsValid(std::string* error) const;
};

/// Open-circuit cell voltage at discharged fraction `dic` in [0, 1] (thesis algorithm 2.1):
///   dic <= 0.20 : -14.029 dic^3 + 16.975 dic^2 - 5.3339 dic + 4.2
///   dic <  0.70 : -0.2 dic + 3.74
///   otherwise   : -48 dic^3 + 89.6 dic^2 - 55.08 dic + 14.716
/// 4.2 V full, 1.236 V empty; continuous at both breaks (3.700 V and 3.600 V).
double CellVoltage(double dic);

/// Battery state: how much charge has been drawn.
struct BatteryState {
  double discharged_ah = 0.0;
  double current_a = 0.0;  ///< last current drawn

  /// Discharged fraction (the thesis' DiC), clamped to [0, 1].
  double Dic(const BatteryParams& p) const;
  /// State of charge, 1 - DiC.
  double Soc(const BatteryParams& p) const { return 1.0 - Dic(p); }
  bool Empty(const BatteryParams& p) const { return Dic(p) >= 1.0; }
};

/// Terminal voltage of the pack while it delivers `current_a`.
double PackVoltage(const BatteryParams& p, const BatteryState& s, double current_a);

/// Draws `current_a` for `dt_s` seconds; `drain_multiplier` > 1 models a faulty cell or a leak.
void Drain(const BatteryParams& p,
           double current_a,
           double dt_s,
           double drain_multiplier,
           BatteryState* s);

}  // namespace swarm::physics
