// A mission placed across hosts (swarm_launch --hosts): the placement file says which host
// runs what. The commands are printed, written as a script per host, or (--netns) run here on
// a laboratory network with a namespace per host, links cut at the mission times asked.
#pragma once

#include "options.hpp"
#include "swarm/mission/scenario.hpp"

namespace swarm::launch {

/// @returns the exit code: the ground station's when it failed, 2 on bad options or
/// placement, 77 when --netns cannot build a laboratory network here.
int RunPlaced(const Options& o, const mission::Scenario& scenario);

}  // namespace swarm::launch
