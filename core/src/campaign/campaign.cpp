// Fault campaigns: the names of the fault, target and invariant vocabularies, the faults a
// seed draws, and the leader invariant judged from a real run's observed states. One seed's
// run in simulation is SeedRun's (seed_run.hpp).
#include "swarm/campaign/campaign.hpp"

#include "seed_run.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

namespace swarm::campaign {

namespace {

using types::AgentId;

constexpr const char* kActionNames[kFaultActions] = {
    "kill",       "freeze", "motor",     "battery_drain", "sensor_noise",
    "comms_mute", "crash",  "partition", "ground_station"};
constexpr const char* kRuleNames[] = {"id", "leader", "follower", "random", "searcher", "rescuer"};
constexpr const char* kInvariantNames[kInvariants] = {"one_leader_per_term",
                                                      "leader_within_bound",
                                                      "cells_held",
                                                      "detection_delivered",
                                                      "no_collision",
                                                      "mission_completes",
                                                      "scenario_valid",
                                                      "no_stall",
                                                      "every_survivor_reported",
                                                      "no_healthy_crash",
                                                      "no_healthy_loss",
                                                      "min_separation"};

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  if (!(hi > lo)) return lo;
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

}  // namespace

const char* ToString(FaultAction a) { return kActionNames[static_cast<int>(a)]; }

std::optional<FaultAction> FaultActionFromString(const std::string& s) {
  for (int k = 0; k < kFaultActions; ++k) {
    if (s == kActionNames[k]) return static_cast<FaultAction>(k);
  }
  return std::nullopt;
}

const char* ToString(Invariant i) { return kInvariantNames[static_cast<int>(i)]; }

std::optional<Invariant> InvariantFromString(const std::string& s) {
  for (int k = 0; k < kInvariants; ++k) {
    if (s == kInvariantNames[k]) return static_cast<Invariant>(k);
  }
  return std::nullopt;
}

const char* ToString(TargetRule r) { return kRuleNames[static_cast<int>(r)]; }

std::optional<TargetRule> TargetRuleFromString(const std::string& s) {
  for (int k = 0; k < 6; ++k) {
    if (s == kRuleNames[k]) return static_cast<TargetRule>(k);
  }
  return std::nullopt;
}

bool FitsTarget(
    TargetRule rule, AgentId candidate, types::Role role, AgentId wanted, AgentId leader) {
  switch (rule) {
    case TargetRule::kId:
      return candidate == wanted;
    case TargetRule::kLeader:
      return candidate == leader;
    case TargetRule::kFollower:
      return candidate != leader;
    case TargetRule::kRandom:
      return true;
    case TargetRule::kSearcher:
      return role == types::Role::kSearch;
    case TargetRule::kRescuer:
      return role == types::Role::kRescue;
  }
  return false;
}

types::FaultCommand HookFault(const PlannedFault& f,
                              AgentId target,
                              std::uint64_t fault_id,
                              double t) {
  types::FaultCommand fc;
  fc.target_id = target;
  fc.fault_id = fault_id;
  fc.index = static_cast<std::uint16_t>(f.index);
  fc.magnitude = f.magnitude;
  fc.start_mission_s = t;
  fc.duration_s = f.duration_s;
  switch (f.action) {
    case FaultAction::kMotor:
      fc.kind = types::FaultKind::kMotor;
      break;
    case FaultAction::kBatteryDrain:
      fc.kind = types::FaultKind::kBatteryDrain;
      break;
    case FaultAction::kSensorNoise:
      fc.kind = types::FaultKind::kSensorNoise;
      break;
    case FaultAction::kCommsMute:
      fc.kind = types::FaultKind::kCommsMute;
      break;
    default:
      fc.kind = types::FaultKind::kCrash;
      break;
  }
  return fc;
}

double LongestLeaderlessSpell(const std::vector<ObservedState>& states,
                              const std::vector<AgentId>& agents,
                              const std::vector<Absence>& absences,
                              const std::vector<std::pair<double, double>>& blind,
                              double stale_s,
                              double step_s) {
  if (states.empty() || !(step_s > 0.0)) return 0.0;
  std::map<AgentId, const ObservedState*> latest;
  std::set<AgentId> failed;
  bool had_leader = false;
  double leaderless_since = -1.0, worst = 0.0;
  std::size_t k = 0;
  const double t0 = states.front().t;
  const double t_end = states.back().t - stale_s;  // the last states say nothing after
  for (long i = 0; t0 + static_cast<double>(i) * step_s < t_end; ++i) {
    const double t = t0 + static_cast<double>(i) * step_s;
    for (; k < states.size() && states[k].t <= t; ++k) {
      latest[states[k].agent] = &states[k];
      if (states[k].failed) failed.insert(states[k].agent);
    }
    bool dark = false;
    for (const auto& [from, to] : blind) dark = dark || (t >= from && t <= to + stale_s);
    if (dark) {
      leaderless_since = -1.0;
      continue;
    }
    std::vector<AgentId> reach;
    std::size_t electorate = 0;
    for (AgentId a : agents) {
      if (failed.count(a)) continue;
      ++electorate;
      bool away = false;
      for (const auto& w : absences) away = away || (w.agent == a && t >= w.from && t <= w.to);
      // Unheard is not leaderless: an agent the observer has no fresh state of says nothing
      // of the swarm (it stays in the electorate, out of reach).
      const auto it = latest.find(a);
      const bool heard = it != latest.end() && t - it->second->t < stale_s;
      if (!away && heard) reach.push_back(a);
    }
    if (2 * reach.size() <= electorate) {
      leaderless_since = -1.0;  // no quorum within reach: nothing is owed
      continue;
    }
    bool led = false;
    for (AgentId l : reach) {
      std::size_t follow = 0;
      for (AgentId m : reach) {
        const auto it = latest.find(m);
        follow += it != latest.end() && t - it->second->t < stale_s && it->second->leader == l;
      }
      led = led || 2 * follow > reach.size();
    }
    if (led) {
      had_leader = true;
      leaderless_since = -1.0;
    } else if (leaderless_since < 0.0) {
      leaderless_since = t;
    } else if (had_leader) {
      worst = std::max(worst, t - leaderless_since);
    }
  }
  return worst;
}

DrawnRun DrawRun(const Campaign& campaign, std::uint64_t seed) {
  DrawnRun d;
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + 17);
  const NetworkFaults& nf = campaign.network;
  d.loss = Uniform(rng, nf.loss_min, nf.loss_max);
  d.duplicate = Uniform(rng, nf.duplicate_min, nf.duplicate_max);
  d.faults = campaign.timed;
  const RandomFaults& rf = campaign.random;
  if (!rf.actions.empty() && rf.count_max > 0) {
    const int n = std::uniform_int_distribution<int>(std::max(0, rf.count_min),
                                                     std::max(rf.count_min, rf.count_max))(rng);
    for (int k = 0; k < n; ++k) {
      PlannedFault f;
      f.action =
          rf.actions[std::uniform_int_distribution<std::size_t>(0, rf.actions.size() - 1)(rng)];
      f.target = TargetRule::kRandom;
      if (f.action == FaultAction::kKill || f.action == FaultAction::kCrash) {
        f.target = std::uniform_int_distribution<int>(0, 2)(rng) == 0 ? TargetRule::kLeader
                                                                      : TargetRule::kRandom;
      }
      f.at_s = Uniform(rng, rf.from_s, rf.to_s);
      f.duration_s = Uniform(rng, rf.duration_min_s, rf.duration_max_s);
      switch (f.action) {
        case FaultAction::kMotor:
          f.index = std::uniform_int_distribution<int>(0, 3)(rng);
          f.magnitude = std::uniform_int_distribution<int>(0, 1)(rng) == 0 ? 0.0 : 0.8;
          break;
        case FaultAction::kBatteryDrain:
          f.magnitude = Uniform(rng, 5.0, 40.0);
          break;
        case FaultAction::kSensorNoise:
          f.magnitude = Uniform(rng, 1.5, 4.0);
          break;
        default:
          break;
      }
      d.faults.push_back(f);
    }
  }
  std::stable_sort(d.faults.begin(), d.faults.end(),
                   [](const PlannedFault& a, const PlannedFault& b) { return a.at_s < b.at_s; });
  return d;
}

RunResult RunCampaignSeed(const mission::Scenario& scenario,
                          const Campaign& campaign,
                          std::uint64_t seed,
                          const sim::MissionSimParams& base) {
  return SeedRun(scenario, campaign, seed, base).Run();
}

}  // namespace swarm::campaign
