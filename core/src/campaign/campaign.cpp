#include "swarm/campaign/campaign.hpp"

#include "swarm/coordination/allocation.hpp"
#include "swarm/ledger/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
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

// What the run keeps about a fault until its recovery is measured.
struct Watch {
  AgentId victim = types::kNoAgent;
  double p0 = 0.0;          // protocol time of the fault
  bool detect = false;      // silent: wait for every connected peer to know
  bool reallocate = false;  // a searcher with cells left: wait for an allocation without it
  std::size_t allocations = 0;
  double with_quorum_s = 0.0;  // of the wait, the time a quorum was connected
};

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

// Over 80 lines (its capturing lambdas): #23 (M13) splits it into a run object; kept whole
// until then so that the split moves it once.
RunResult RunCampaignSeed(const mission::Scenario& scenario,
                          const Campaign& campaign,
                          std::uint64_t seed,
                          const sim::MissionSimParams& base) {
  RunResult result;
  result.seed = seed;
  const DrawnRun drawn = DrawRun(campaign, seed);
  std::mt19937_64 rng(seed * 0xD1B54A32D192ED03ULL + 5);  // targets, partitions
  sim::MissionSimParams params = base;
  const NetworkFaults& nf = campaign.network;
  result.loss = drawn.loss;
  result.duplicate = drawn.duplicate;
  params.network.loss = result.loss;
  params.network.duplicate = result.duplicate;
  params.network.latency_min_s = nf.latency_min_s;
  params.network.latency_max_s = std::max(nf.latency_min_s, nf.latency_max_s);
  sim::MissionSim sim(scenario, params, seed);
  const double max_t =
      campaign.max_mission_s > 0.0 ? campaign.max_mission_s : scenario.max_duration_s + 300.0;
  const std::vector<PlannedFault>& plan = drawn.faults;

  std::set<AgentId> killed;   // dead for good (kill, or a crash fault)
  std::set<AgentId> hurt;     // may come down by the fault (motor, drain, crash, kill)
  std::set<AgentId> drained;  // a battery fault: not an able searcher any more
  std::map<double, std::vector<std::function<void()>>> ends;  // mission time -> restore
  std::vector<Watch> watches;
  std::uint64_t fault_id = 0;
  const auto ids = sim.ids();
  auto alive = [&](AgentId id) { return sim.Alive(id) && !sim.Frozen(id); };
  auto failed = [&](AgentId id) { return sim.agent(id).brain().mode() == types::Mode::kFailed; };
  auto leader_now = [&]() -> AgentId {
    for (AgentId id : ids) {
      if (alive(id) &&
          sim.agent(id).brain().election().role() == coordination::ElectionRole::kLeader) {
        return id;
      }
    }
    return types::kNoAgent;
  };
  auto pick = [&](TargetRule rule, AgentId id) -> AgentId {
    std::vector<AgentId> c;
    const AgentId leader = leader_now();
    for (AgentId a : ids) {
      if (!alive(a) || failed(a)) continue;
      if (FitsTarget(rule, a, sim.scenario().FindAgent(a)->role, id, leader)) c.push_back(a);
    }
    if (c.empty()) return types::kNoAgent;
    return c[std::uniform_int_distribution<std::size_t>(0, c.size() - 1)(rng)];
  };
  // Area only `victim` has swept (lost with it, to be swept again).
  auto coverage_only = [&](AgentId victim) {
    const auto& mine = sim.agent(victim).brain().coverage();
    std::vector<std::uint8_t> others = sim.tracker().grid().bits();
    for (AgentId a : ids) {
      if (a == victim || !sim.Alive(a)) continue;
      const auto& b = sim.agent(a).brain().coverage().bits();
      for (std::size_t k = 0; k < others.size() && k < b.size(); ++k) others[k] |= b[k];
    }
    int only = 0;
    for (int c : mine.AreaCells()) {
      const bool theirs = (others[static_cast<std::size_t>(c / 8)] >> (c % 8)) & 1u;
      if (mine.Swept(c) && !theirs) ++only;
    }
    return mine.AreaCells().empty()
               ? 0.0
               : static_cast<double>(only) / static_cast<double>(mine.AreaCells().size());
  };
  auto watch_loss = [&](AgentId victim, bool silent) {
    Watch w;
    w.victim = victim;
    w.p0 = sim.protocol_time();
    w.detect = silent;
    // A re-allocation is owed when the victim still held uncovered cells (as it saw them); an
    // agent whose own share was done leaves nothing to hand on.
    const brain::Brain& b = sim.agent(victim).brain();
    std::vector<AgentId> others;
    for (AgentId a : ids) {
      if (a != victim) others.push_back(a);
    }
    w.reallocate = b.role() == types::Role::kSearch && !b.search_complete() &&
                   sim.tracker().coverage() < 1.0 &&
                   !coordination::OrphanCells(b.allocation(), b.coverage(), others).empty();
    w.allocations = sim.allocations().size();
    watches.push_back(w);
    result.metrics.coverage_lost.push_back(coverage_only(victim));
  };
  auto apply = [&](const PlannedFault& f) {
    AppliedFault a;
    a.fault = f;
    const double t = sim.mission_time();
    if (f.action == FaultAction::kPartition) {
      // A random minority (at least one agent) cut off with nobody else.
      std::vector<AgentId> live;
      for (AgentId id : ids) {
        if (alive(id)) live.push_back(id);
      }
      if (live.size() < 2) {
        a.what = "partition: fewer than 2 agents alive";
      } else {
        std::shuffle(live.begin(), live.end(), rng);
        const auto n = std::uniform_int_distribution<std::size_t>(1, live.size() / 2)(rng);
        std::map<AgentId, int> group;
        a.what = "partition: {";
        for (std::size_t k = 0; k < n; ++k) {
          group[live[k]] = 1;
          a.what += (k ? "," : "") + std::to_string(live[k]);
        }
        a.what += "} cut off for " + std::to_string(std::lround(f.duration_s)) + " s";
        sim.Partition(group);
        a.applied = true;
        ends[t + f.duration_s].push_back([&sim] { sim.Heal(); });
      }
      result.faults.push_back(a);
      return;
    }
    if (f.action == FaultAction::kGroundStation) {
      sim.CrashGroundStation();
      ends[t + f.duration_s].push_back([&sim] { sim.RestartGroundStation(); });
      a.applied = true;
      a.what = "ground station killed, restarted after " +
               std::to_string(std::lround(f.duration_s)) + " s";
      result.faults.push_back(a);
      return;
    }
    const AgentId target = pick(f.target, f.id);
    a.target = target;
    if (target == types::kNoAgent) {
      a.what = std::string(ToString(f.action)) + ": no agent fits '" + ToString(f.target) + "'";
      result.faults.push_back(a);
      return;
    }
    a.applied = true;
    const std::string who = "agent " + std::to_string(target);
    const types::FaultCommand fc = HookFault(f, target, ++fault_id, t);
    switch (f.action) {
      case FaultAction::kKill:
        watch_loss(target, true);
        sim.Crash(target);
        killed.insert(target);
        hurt.insert(target);
        a.what = who + " killed";
        break;
      case FaultAction::kFreeze:
        watch_loss(target, true);
        sim.Freeze(target);
        ends[t + f.duration_s].push_back([&sim, target] { sim.Thaw(target); });
        a.what = who + " frozen for " + std::to_string(std::lround(f.duration_s)) + " s";
        break;
      case FaultAction::kCrash:
        watch_loss(target, false);
        sim.Fail(target, "crash fault");
        killed.insert(target);
        hurt.insert(target);
        a.what = who + " crashed (announced)";
        break;
      case FaultAction::kMotor:
        sim.AddFault(target, fc);
        if (f.magnitude < 0.5) {
          hurt.insert(target);
          watch_loss(target, false);
        }
        a.what = who + " motor " + std::to_string(f.index) + " x" + std::to_string(f.magnitude);
        break;
      case FaultAction::kBatteryDrain:
        sim.AddFault(target, fc);
        hurt.insert(target);
        drained.insert(target);
        a.what = who + " battery drain x" + std::to_string(std::lround(f.magnitude));
        break;
      case FaultAction::kSensorNoise:
        sim.AddFault(target, fc);
        a.what = who + " sensor noise x" + std::to_string(f.magnitude);
        break;
      case FaultAction::kCommsMute:
        sim.AddFault(target, fc);
        watch_loss(target, true);
        a.what = who + " radio silent for " + std::to_string(std::lround(f.duration_s)) + " s";
        break;
      case FaultAction::kPartition:
      case FaultAction::kGroundStation:
        break;
    }
    result.faults.push_back(a);
  };

  auto violate = [&](Invariant inv, const std::string& detail) {
    // One of each invariant per run is enough to fail it; the first says the most.
    for (const auto& v : result.violations) {
      if (v.invariant == inv) return;
    }
    result.violations.push_back({inv, detail, sim.mission_time()});
  };

  std::size_t next = 0;
  double leaderless_since = -1.0;  // protocol time; negative: not leaderless
  bool had_leader = false;
  const double bound = campaign.bounds.leader_within_s;
  while (sim.mission_time() < max_t) {
    const double t = sim.mission_time();
    while (next < plan.size() && plan[next].at_s <= t) apply(plan[next++]);
    while (!ends.empty() && ends.begin()->first <= t) {
      for (auto& f : ends.begin()->second) f();
      ends.erase(ends.begin());
    }
    const double last_p = sim.protocol_time();
    sim.Step();
    const double p = sim.protocol_time();

    // Leader: the connected majority of the live agents (not failed, not muted, not frozen)
    // has one, which most of them follow.
    std::vector<AgentId> live;
    for (AgentId id : ids) {
      if (alive(id) && !failed(id) && !sim.agent(id).CommsMuted(sim.mission_time())) {
        live.push_back(id);
      }
    }
    // The electorate: every agent but those that announced their failure (a silent one may be
    // alive behind a partition, so it stays). A quorum is more than half of it.
    std::size_t electorate = 0;
    for (AgentId id : ids) electorate += !failed(id);  // a dead agent keeps its last mode
    std::vector<AgentId> majority;
    for (AgentId a : live) {
      std::vector<AgentId> g;
      for (AgentId b : live) {
        if (sim.network().Connected(a, b)) g.push_back(b);
      }
      if (2 * g.size() > electorate) {
        majority = g;
        break;
      }
    }
    if (!majority.empty()) {
      bool led = false;
      for (AgentId l : majority) {
        if (sim.agent(l).brain().election().role() != coordination::ElectionRole::kLeader) {
          continue;
        }
        std::size_t follow = 0;
        for (AgentId m : majority) follow += sim.agent(m).brain().election().leader() == l;
        led = led || 2 * follow > majority.size();
      }
      if (led) {
        if (leaderless_since >= 0.0 && had_leader) {
          result.metrics.elect_s.push_back(p - leaderless_since);
        }
        leaderless_since = -1.0;
        had_leader = true;
      } else if (leaderless_since < 0.0) {
        leaderless_since = p;
      } else if (had_leader && p - leaderless_since > bound) {
        violate(Invariant::kLeaderWithinBound,
                "a connected majority of " + std::to_string(majority.size()) +
                    " agents without a leader for more than " + std::to_string(bound) + " s");
      }
    } else {
      leaderless_since = -1.0;  // no quorum connected: nothing is owed
    }

    // Recovery figures: failure known to every connected peer; the area re-allocated.
    for (auto it = watches.begin(); it != watches.end();) {
      bool done = true;
      if (it->detect) {
        bool all = true;
        for (AgentId m : live) {
          if (m == it->victim || !sim.network().Connected(m, majority.empty() ? m : majority[0]))
            continue;
          const auto& members = sim.agent(m).brain().membership().members();
          const auto mi = members.find(it->victim);
          all = all && mi != members.end() &&
                (mi->second.status == coordination::MemberStatus::kLost ||
                 mi->second.status == coordination::MemberStatus::kFailed);
        }
        if (all) {
          result.metrics.detect_s.push_back(p - it->p0);
          it->detect = false;
        }
        // A thawed or unmuted agent back before everyone noticed: nothing left to detect.
        const bool back = !killed.count(it->victim) && alive(it->victim) &&
                          !sim.agent(it->victim).CommsMuted(sim.mission_time());
        if (back) it->detect = false;
        done = !it->detect;
      }
      if (it->reallocate) {
        if (!majority.empty()) it->with_quorum_s += p - last_p;
        const auto& allocs = sim.allocations();
        for (std::size_t k = it->allocations; k < allocs.size() && it->reallocate; ++k) {
          const bool without =
              std::none_of(allocs[k].assignments.begin(), allocs[k].assignments.end(),
                           [&](const auto& as) { return as.agent_id == it->victim; });
          if (without) {
            result.metrics.reallocate_s.push_back(p - it->p0);
            result.metrics.reallocate_with_quorum_s.push_back(it->with_quorum_s);
            it->reallocate = false;
          }
        }
        it->allocations = allocs.size();
        if (sim.tracker().coverage() >= 1.0) it->reallocate = false;  // nothing left to give
        done = done && !it->reallocate;
      }
      it = done ? watches.erase(it) : it + 1;
    }

    if (sim.tracker().MissionComplete() && next >= plan.size() && ends.empty()) break;
  }
  // Windows still open at the end close now, so the final checks see the swarm whole.
  for (auto& [at, fs] : ends) {
    for (auto& f : fs) f();
  }

  // --- The invariants at the end.
  for (const auto& [term, leaders] : sim.leaders_by_term()) {
    if (leaders.size() > 1) {
      std::string who;
      for (AgentId l : leaders) who += (who.empty() ? "" : ", ") + std::to_string(l);
      violate(Invariant::kOneLeaderPerTerm, "term " + std::to_string(term) + " had leaders " + who);
    }
  }
  if (sim.partition_violations() > 0) {
    violate(Invariant::kCellsHeld,
            std::to_string(sim.partition_violations()) +
                " allocation(s) did not hold every uncovered cell exactly once");
  }
  if (sim.min_separation_m() < campaign.bounds.min_separation_m) {
    const auto& c = sim.closest();
    violate(Invariant::kNoCollision,
            "agents " + std::to_string(c.a) + " (" + types::ToString(c.mode_a) + ") and " +
                std::to_string(c.b) + " (" + types::ToString(c.mode_b) + ") came within " +
                std::to_string(sim.min_separation_m()) + " m at " +
                std::to_string(std::lround(c.mission_time_s)) + " s, at (" +
                std::to_string(c.p_a.x()) + ", " + std::to_string(c.p_a.y()) + ", " +
                std::to_string(c.p_a.z()) + ") and (" + std::to_string(c.p_b.x()) + ", " +
                std::to_string(c.p_b.y()) + ", " + std::to_string(c.p_b.z()) + ")");
  }
  for (AgentId id : ids) {
    if (!sim.Alive(id) || hurt.count(id)) continue;
    if (sim.agent(id).View().crashed) {
      violate(Invariant::kNoCollision, "agent " + std::to_string(id) + " hit the terrain unharmed");
    }
  }
  // Every report an agent still holds reached the ground station (counted once, by id).
  if (sim.GroundStationUp()) {
    for (AgentId id : ids) {
      if (!sim.Alive(id)) continue;
      for (const auto& [did, d] : sim.agent(id).brain().detections()) {
        // Delivered, or its survivor reached the ground station in another report (of an
        // agent that saw it after the first reporter died with its report unsent).
        bool known = sim.tracker().detections().count(did) > 0;
        for (const auto& [gid, g] : sim.tracker().detections()) {
          known = known || (g.p_W.head<2>() - d.p_W.head<2>()).norm() <= 15.0;
        }
        if (!known) {
          violate(Invariant::kDetectionDelivered,
                  "report " + std::to_string(did) + " (made at " +
                      std::to_string(std::lround(d.mission_time_s)) + " s) held by agent " +
                      std::to_string(id) + " (" + types::ToString(sim.agent(id).brain().mode()) +
                      ") never reached the ground station");
        }
      }
    }
  }
  // The mission completes while an able searcher survives.
  bool able = false;
  for (AgentId id : ids) {
    const auto& spec = *sim.scenario().FindAgent(id);
    if (spec.role != types::Role::kSearch || !sim.Alive(id) || failed(id) || drained.count(id) ||
        hurt.count(id)) {
      continue;
    }
    able = true;
  }
  result.completed = sim.tracker().MissionComplete();
  if (able && !result.completed) {
    violate(Invariant::kMissionCompletes, "not complete at " + std::to_string(sim.mission_time()) +
                                              " s with an able searcher alive (coverage " +
                                              std::to_string(sim.tracker().coverage()) + ")");
  }
  result.mission_time_s = sim.mission_time();
  result.coverage = sim.tracker().coverage();
  result.survivors_found = sim.tracker().TrueSurvivorsFound();
  result.survivors_rescued = sim.tracker().TrueSurvivorsRescued();
  result.search_s = sim.tracker().search_complete_s().value_or(-1.0);
  result.min_separation_m = sim.min_separation_m();
  result.outcome = ToString(
      ledger::Judge(sim.scenario(), sim.tracker(), {result.completed, sim.mission_time(), true})
          .outcome);
  result.metrics.duplicate_survivor_reports =
      static_cast<int>(sim.tracker().detections().size()) - sim.tracker().SurvivorsReported();
  return result;
}

}  // namespace swarm::campaign
