// Campaign files (YAML): the scenario, the network faults, timed and randomised faults, the
// invariants' bounds and how many seeds or runs. One file drives both layers of the harness.
#pragma once

#include <string>
#include <vector>

#include "swarm/campaign/campaign.hpp"
#include "swarm/mission/scenario.hpp"

namespace swarm::faults {

struct CampaignFile {
  std::string path;
  std::string scenario_path;  ///< resolved against the campaign file's directory
  campaign::Campaign campaign;
  int seeds = 100;          ///< deterministic simulation: seeds per campaign
  int runs = 3;             ///< real processes: runs per campaign
  double time_scale = 0.0;  ///< mission s per wall s, both layers (0: the scenario's)
};

/// Loads and checks a campaign file. @throws mission::ScenarioError with one
/// "FILE:LINE: FIELD: reason (got VALUE)" line per problem.
CampaignFile LoadCampaignFile(const std::string& path);
/// The same, from the file's text; path names it in the problems and resolves the scenario.
CampaignFile ParseCampaignFile(const std::string& text, const std::string& path);

/// Loads the campaign and its scenario (or `scenario_override`), printing every problem to
/// stderr. @returns false when either is bad (the caller exits 2).
bool LoadCampaignAndScenario(const std::string& campaign_path,
                             const std::string& scenario_override,
                             CampaignFile* file,
                             mission::Scenario* scenario,
                             std::string* scenario_path);

}  // namespace swarm::faults
