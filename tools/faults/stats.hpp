// Figures over many runs (quantiles of a sample) and where a campaign's verdict goes by default:
// shared by the simulation campaigns and the mission fuzzer.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace swarm::faults {

/// {n, mean, p50, p99, max} of v times `scale`; {n: 0} when empty.
nlohmann::json Stats(std::vector<double> v, double scale = 1.0);
/// "p50 .. p99 .. max .. unit (n = ..)", or "none measured".
std::string StatsLine(const nlohmann::json& s, const char* unit);
/// runs/faults/NAME-YYYYmmdd-HHMMSS
std::string DefaultOut(const std::string& name);

}  // namespace swarm::faults
