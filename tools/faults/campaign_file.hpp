// Campaign files (YAML): the scenario, the network faults, timed and randomised faults, the
// invariants' bounds and how many seeds or runs. One file drives both layers of the harness.
#pragma once

#include <string>
#include <vector>

#include "swarm/brain/campaign.hpp"

namespace swarm::faults {

struct CampaignFile {
  std::string path;
  std::string scenario_path;  ///< resolved against the campaign file's directory
  brain::Campaign campaign;
  int seeds = 100;  ///< deterministic simulation: seeds per campaign
  int runs = 3;     ///< real processes: runs per campaign
};

/// Loads and checks a campaign file. @throws mission::ScenarioError with one
/// "FILE:LINE: FIELD: reason (got VALUE)" line per problem.
CampaignFile LoadCampaignFile(const std::string& path);

}  // namespace swarm::faults
