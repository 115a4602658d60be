// One host's mission (swarm_launch without --hosts): the scenario's agents (or its first
// --agents) and the ground station started here, on one epoch, the processes of a large swarm
// staggered; the ground station supervised to its end (or the console run in this terminal),
// then every process stopped and how each ended reported.
#pragma once

#include "options.hpp"
#include "swarm/mission/scenario.hpp"

namespace swarm::launch {

/// @returns the exit code: the ground station's when it failed, 2 on bad options.
int RunLocal(const Options& o, const mission::Scenario& scenario);

}  // namespace swarm::launch
