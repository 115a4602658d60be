// Random valid scenarios, to fuzz the mission itself: areas convex and concave, bases inside
// and outside, survivors anywhere (inside, on edges, on corners, on peaks), terrain, wind with
// and without turbulence, every strategy. Pure: the scenario is a function of its seed.
#pragma once

#include <cstdint>
#include <string>

namespace swarm::mission {

struct GeneratorParams {
  int min_vertices = 3, max_vertices = 12;
  double min_area_km2 = 0.1, max_area_km2 = 3.0;
  int min_agents = 1, max_agents = 25;
  int max_survivors = 12;
  double max_wind_m_s = 10.0;  ///< at 20 ft
  double max_peak_m = 150.0;
  bool IsValid(std::string* error) const;
};

/// The YAML text of scenario `seed` (its name is `random_<seed>`); LoadScenario parses it.
/// @throws std::invalid_argument if the params are not valid.
std::string RandomScenarioYaml(std::uint64_t seed, const GeneratorParams& params = {});

}  // namespace swarm::mission
