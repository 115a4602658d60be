// swarm_faults fuzz: the mission itself fuzzed with random valid scenarios in deterministic
// simulation (mission::RandomScenarioYaml), each judged by the mission's verdict and the
// swarm's invariants; every failing scenario is written out with the command that replays it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarm/mission/generator.hpp"

namespace swarm::faults {

struct FuzzOptions {
  int count = 100;
  std::uint64_t first_seed = 1;
  std::optional<std::uint64_t> seed;  ///< one scenario only (a replay)
  int jobs = 2;
  std::string out;
  bool quiet = false;
  double min_separation_m = 5.0;
  /// The invariants whose violation fails the run (all of them if empty); the others are
  /// counted and printed all the same.
  std::vector<std::string> require;
  mission::GeneratorParams generator;
};

/// Exit 0: every scenario held (the required invariants); 4 (kExitViolation): some did not;
/// 2: bad options (an unknown invariant among `require`).
int RunFuzz(const FuzzOptions& o);

}  // namespace swarm::faults
