// Battery discharge (thesis algorithm 2.1, corrected).
#include "swarm/physics/battery.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::physics {

bool BatteryParams::IsValid(std::string* error) const {
  if (cells < 1 || cells > 14) {
    if (error) *error = "battery cells must be in [1, 14]";
    return false;
  }
  if (!(capacity_ah > 0.0) || !(internal_resistance_ohm >= 0.0)) {
    if (error) *error = "battery capacity must be positive and resistance non-negative";
    return false;
  }
  return true;
}

double CellVoltage(double dic) {
  const double d = std::clamp(dic, 0.0, 1.0);
  // The printed algorithm nests the second `if` inside the first; the curve (fig. 2.3) and its
  // continuity at 0.20 and 0.70 show it is one if / else-if / else chain.
  if (d <= 0.20) return ((-14.029 * d + 16.975) * d - 5.3339) * d + 4.2;
  if (d < 0.70) return -0.2 * d + 3.74;
  return ((-48.0 * d + 89.6) * d - 55.08) * d + 14.716;
}

double BatteryState::Dic(const BatteryParams& p) const {
  return std::clamp(discharged_ah / p.capacity_ah, 0.0, 1.0);
}

double PackVoltage(const BatteryParams& p, const BatteryState& s, double current_a) {
  if (p.ideal) return p.cells * 4.2;
  const double open_circuit = p.cells * CellVoltage(s.Dic(p));
  return std::max(0.0, open_circuit - p.internal_resistance_ohm * current_a);
}

void Drain(const BatteryParams& p,
           double current_a,
           double dt_s,
           double drain_multiplier,
           BatteryState* s) {
  s->current_a = current_a;
  if (p.ideal) return;
  s->discharged_ah += std::max(0.0, current_a) * drain_multiplier * dt_s / 3600.0;
}

}  // namespace swarm::physics
