// swarm_faults run: fault campaigns over real processes.
#pragma once

#include <cstdint>
#include <string>

#include "swarm/app/process.hpp"

namespace swarm::faults {

struct LiveOptions {
  std::string campaign;
  std::string scenario;  ///< overrides the campaign's
  int runs = 0;          ///< 0: the campaign's
  std::uint64_t first_run = 1;
  double time_scale = 0.0;  ///< 0: the scenario's
  std::string out;
  std::string bin_dir;
  bool verbose = false;
  /// Each agent, the ground station and the harness on a host of its own (network namespaces):
  /// partitions and network loss then act on real packets. Needs root.
  bool netns = false;
  app::DdsOptions dds;
};

/// `swarm_faults run --netns` where namespaces cannot be made: nothing was run.
constexpr int kExitSkipped = 77;

int RunLive(const LiveOptions& o);

}  // namespace swarm::faults
