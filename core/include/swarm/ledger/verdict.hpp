// The mission's verdict: complete, complete with losses, or incomplete, with every reason. A
// mission is complete only when every owed cell was swept, every survivor the scenario's truth
// places in the area was reported (and, with rescuers, served), and no agent failed or went
// silent unless an injected fault hit it. Pure: the ground station, the simulation and the
// fault harness judge alike.
#pragma once

#include <string>
#include <vector>

#include "swarm/ledger/tracker.hpp"

namespace swarm::ledger {

enum class Outcome { kComplete, kCompleteWithLosses, kIncomplete };
const char* ToString(Outcome outcome);

/// Process exit status of an outcome: 0 complete, 3 incomplete, 4 complete with losses.
int ExitCode(Outcome outcome);
constexpr int kExitIncomplete = 3;
constexpr int kExitLosses = 4;

struct VerdictReason {
  std::string code;   ///< timeout, coverage, unreported_survivor, unserved_report,
                      ///< rescue_exhausted, agent_failed, agent_lost, agent_missing
  std::string text;   ///< for the operator
  bool loss = false;  ///< an agent lost (not a part of the mission left undone)
};

struct Verdict {
  Outcome outcome = Outcome::kIncomplete;
  std::vector<VerdictReason> reasons;
};

struct VerdictInputs {
  bool ended = false;   ///< the mission ran to its end (MissionComplete held), not timed out
  double time_s = 0.0;  ///< mission time of the verdict
  /// The scenario's survivors are the truth (simulation, an exercise): each must be reported.
  bool truth = true;
};

Verdict Judge(const mission::Scenario& scenario,
              const MissionTracker& tracker,
              const VerdictInputs& in);

}  // namespace swarm::ledger
