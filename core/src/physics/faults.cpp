// Fault windows.
#include "swarm/physics/faults.hpp"

#include <cmath>

namespace swarm::physics {

bool FaultWindow::IsValid(std::string* error) const {
  if (kind == Kind::kMotorThrust && (motor < 0 || motor >= kRotors)) {
    if (error) *error = "fault motor index must be in [0, 3]";
    return false;
  }
  if (!(factor >= 0.0) || !std::isfinite(factor) || !std::isfinite(start_s)) {
    if (error) *error = "fault factor must be non-negative and times finite";
    return false;
  }
  return true;
}

ActiveFaults FaultsAt(const std::vector<FaultWindow>& windows, double t) {
  ActiveFaults a;
  for (const auto& w : windows) {
    if (!w.ActiveAt(t)) continue;
    switch (w.kind) {
      case FaultWindow::Kind::kMotorThrust:
        a.thrust_scale[w.motor] *= w.factor;
        break;
      case FaultWindow::Kind::kBatteryDrain:
        a.battery_drain *= w.factor;
        break;
      case FaultWindow::Kind::kSensorNoise:
        a.sensor_noise *= w.factor;
        break;
    }
  }
  return a;
}

}  // namespace swarm::physics
