// The mission's verdict.
#include "swarm/ledger/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarm::ledger {
namespace {

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string At(const Eigen::Vector2d& p) {
  return "(" + Fixed(p.x(), 0) + ", " + Fixed(p.y(), 0) + ")";
}

bool HasRescuers(const mission::Scenario& sc) {
  return std::any_of(sc.agents.begin(), sc.agents.end(),
                     [](const auto& a) { return a.role == types::Role::kRescue; });
}

void JudgeSearch(const MissionTracker& tr, const VerdictInputs& in, Verdict* v) {
  if (!in.ended) {
    v->reasons.push_back(
        {"timeout", "the mission had not ended at " + Fixed(in.time_s, 0) + " s", false});
  }
  if (tr.coverage() < 1.0 - 1e-12) {
    // Short of the whole area shows as short of 100 %: 99.96 % is not "100.0 %".
    const double percent = 100.0 * tr.coverage();
    std::string text = Fixed(percent, percent > 99.9 ? 3 : 1) + " % of the area swept";
    if (tr.search_ended_s()) {
      text += "; the search ended short at " + Fixed(*tr.search_ended_s(), 0) +
              (tr.search_timed_out() ? " s (the mission's time ran out)" : " s (no searcher left)");
    }
    if (tr.implausible_coverage_held() > 0) {
      text += "; " + std::to_string(tr.implausible_coverage_held()) +
              " claimed cells held back as implausible";
    }
    v->reasons.push_back({"coverage", text, false});
  }
}

void JudgeSurvivors(const mission::Scenario& sc,
                    const MissionTracker& tr,
                    const VerdictInputs& in,
                    Verdict* v) {
  const bool rescue = HasRescuers(sc);
  if (rescue && tr.rescue_ended_s()) {
    v->reasons.push_back({"rescue_exhausted",
                          "the rescue ended short at " + Fixed(*tr.rescue_ended_s(), 0) +
                              " s: no rescuer left could fly",
                          false});
  }
  if (in.truth) {
    for (const auto& a : tr.Survivors()) {
      const std::string who = "survivor " + std::to_string(a.id) + " at " + At(a.p_W);
      if (!a.reported_s) {
        v->reasons.push_back(
            {"unreported_survivor",
             who + " was never reported" +
                 (a.covered_by != 0 ? " (the report there names survivor " +
                                          std::to_string(a.covered_by) + ": one report covers both)"
                                    : ""),
             false});
      } else if (rescue && !a.rescued) {
        v->reasons.push_back({"unserved_report", who + " was reported but never served", false});
      }
    }
    return;
  }
  if (!rescue) return;
  // No truth: every report must have been served.
  const int unserved = tr.SurvivorsReported() - tr.SurvivorsRescued();
  if (unserved > 0) {
    v->reasons.push_back({"unserved_report",
                          std::to_string(unserved) + " reported survivor(s) never served", false});
  }
}

void JudgeAgents(const mission::Scenario& sc, const MissionTracker& tr, Verdict* v) {
  for (const auto& spec : sc.agents) {
    if (tr.faulted().count(spec.id)) continue;
    const std::string who = "agent " + std::to_string(spec.id);
    if (tr.gone().count(spec.id)) {
      v->reasons.push_back(
          {"agent_lost", who + " went silent (lost) without an injected fault", true});
      continue;
    }
    const auto it = tr.agents().find(spec.id);
    if (it == tr.agents().end()) {
      v->reasons.push_back({"agent_missing", who + " was never heard", true});
    } else if (it->second.mode == types::Mode::kFailed) {
      v->reasons.push_back({"agent_failed",
                            who + " failed at " + At(it->second.p_W.head<2>()) +
                                " (crashed or landed in an emergency) without an injected fault",
                            true});
    }
  }
}

}  // namespace

const char* ToString(Outcome outcome) {
  switch (outcome) {
    case Outcome::kComplete:
      return "complete";
    case Outcome::kCompleteWithLosses:
      return "complete_with_losses";
    case Outcome::kIncomplete:
      return "incomplete";
  }
  return "incomplete";
}

int ExitCode(Outcome outcome) {
  switch (outcome) {
    case Outcome::kComplete:
      return 0;
    case Outcome::kCompleteWithLosses:
      return kExitLosses;
    case Outcome::kIncomplete:
      return kExitIncomplete;
  }
  return kExitIncomplete;
}

Verdict Judge(const mission::Scenario& scenario,
              const MissionTracker& tracker,
              const VerdictInputs& in) {
  Verdict v;
  JudgeSearch(tracker, in, &v);
  JudgeSurvivors(scenario, tracker, in, &v);
  JudgeAgents(scenario, tracker, &v);
  const bool undone = std::any_of(v.reasons.begin(), v.reasons.end(),
                                  [](const VerdictReason& r) { return !r.loss; });
  v.outcome = undone              ? Outcome::kIncomplete
              : v.reasons.empty() ? Outcome::kComplete
                                  : Outcome::kCompleteWithLosses;
  return v;
}

}  // namespace swarm::ledger
