// The invariants of one real-process run, judged from what the ground station recorded (its
// run log and summary) and what the harness did (the faults it injected, whom they hurt, who
// was out of reach when), and the recovery figures measured at the ground station.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarm/campaign/campaign.hpp"
#include "swarm/mission/scenario.hpp"

namespace swarm::faults {

/// A fault as the harness injected it.
struct Injected {
  campaign::PlannedFault fault;
  types::AgentId target = types::kNoAgent;
  bool applied = false;
  double unix_s = 0.0;     ///< when it was applied
  std::uint32_t term = 0;  ///< the term its target's swarm was in (a leader kill)
  bool was_leader = false;
  std::string what;
};

/// What the harness knows of a run once it is over.
struct LiveRecord {
  std::vector<Injected> injected;
  std::set<types::AgentId> hurt;          ///< may come down by its fault
  std::vector<campaign::Absence> absent;  ///< out of reach: killed, frozen, muted, cut off
  std::vector<std::pair<double, double>> gs_outages;  ///< unix s
};

/// Recovery figures over the runs, wall seconds.
struct LiveFigures {
  std::vector<double> detect;      ///< a silent failure until the ground station logs it lost
  std::vector<double> elect;       ///< a leader's fault until a new leader of a later term
  std::vector<double> realloc;     ///< a fault until an allocation without the victim
  std::vector<double> leaderless;  ///< each run's longest leaderless spell with a quorum
};

struct LiveJudgement {
  std::vector<campaign::Violation> violations;      ///< one per invariant at most
  bool complete = false;                            ///< the ground station ended on its --until
  nlohmann::json faults = nlohmann::json::array();  ///< each injected fault, for the verdict
};

/// Judges the run recorded in `dir` (gs_log.jsonl, summary.json); adds its figures.
LiveJudgement JudgeLiveRun(const std::string& dir,
                           const mission::Scenario& scenario,
                           const campaign::Campaign& campaign,
                           const LiveRecord& record,
                           LiveFigures* figures);

}  // namespace swarm::faults
