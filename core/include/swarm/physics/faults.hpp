// Faults as inputs to the simulation: time windows in mission time, applied by the caller.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "swarm/physics/airframe.hpp"

namespace swarm::physics {

struct FaultWindow {
  enum class Kind { kMotorThrust, kBatteryDrain, kSensorNoise };
  Kind kind = Kind::kMotorThrust;
  int motor = 0;        ///< kMotorThrust: rotor index 0..3 (M1..M4)
  double factor = 0.0;  ///< thrust scale (0 cuts the rotor), drain or noise multiplier
  double start_s = 0.0;
  double duration_s = 0.0;  ///< <= 0: until the end

  bool IsValid(std::string* error) const;
  bool ActiveAt(double t_s) const {
    return t_s >= start_s && (duration_s <= 0.0 || t_s < start_s + duration_s);
  }
};

/// What the faults do at one instant.
struct ActiveFaults {
  std::array<double, kRotors> thrust_scale = {1.0, 1.0, 1.0, 1.0};
  double battery_drain = 1.0;
  double sensor_noise = 1.0;
};

/// Combines every window active at t_s (factors of overlapping windows multiply).
ActiveFaults FaultsAt(const std::vector<FaultWindow>& windows, double t_s);

}  // namespace swarm::physics
