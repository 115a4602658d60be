// swarm_faults sim: fault campaigns in deterministic simulation.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace swarm::faults {

/// Exit code when a campaign found an invariant violated.
constexpr int kExitViolation = 4;

struct SimOptions {
  std::string campaign;
  std::string scenario;  ///< overrides the campaign's
  int seeds = 0;         ///< 0: the campaign's
  std::uint64_t first_seed = 1;
  std::optional<std::uint64_t> seed;  ///< one seed only (a replay)
  int jobs = 2;
  std::string out;
  bool verbose = false;
  bool quiet = false;
};

int RunSim(const SimOptions& o);

}  // namespace swarm::faults
