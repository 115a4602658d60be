// One seed of a fault campaign flown in simulation: see seed_run.hpp.
#include "seed_run.hpp"

#include <algorithm>
#include <cmath>

#include "swarm/coordination/allocation.hpp"
#include "swarm/ledger/verdict.hpp"

namespace swarm::campaign {

using types::AgentId;

sim::MissionSimParams SeedRun::Network(const sim::MissionSimParams& base,
                                       const NetworkFaults& nf,
                                       const DrawnRun& drawn) {
  sim::MissionSimParams params = base;
  params.network.loss = drawn.loss;
  params.network.duplicate = drawn.duplicate;
  params.network.latency_min_s = nf.latency_min_s;
  params.network.latency_max_s = std::max(nf.latency_min_s, nf.latency_max_s);
  return params;
}

SeedRun::SeedRun(const mission::Scenario& scenario,
                 const Campaign& campaign,
                 std::uint64_t seed,
                 const sim::MissionSimParams& base)
    : campaign_(campaign),
      max_t_(campaign.max_mission_s > 0.0 ? campaign.max_mission_s
                                          : scenario.max_duration_s + 300.0),
      drawn_(DrawRun(campaign, seed)),
      rng_(seed * 0xD1B54A32D192ED03ULL + 5),
      sim_(scenario, Network(base, campaign.network, drawn_), seed),
      ids_(sim_.ids()) {
  result_.seed = seed;
  result_.loss = drawn_.loss;
  result_.duplicate = drawn_.duplicate;
}

bool SeedRun::Alive(AgentId id) const { return sim_.Alive(id) && !sim_.Frozen(id); }

bool SeedRun::Failed(AgentId id) const {
  return sim_.agent(id).brain().mode() == types::Mode::kFailed;
}

AgentId SeedRun::LeaderNow() const {
  for (AgentId id : ids_) {
    if (Alive(id) &&
        sim_.agent(id).brain().election().role() == coordination::ElectionRole::kLeader) {
      return id;
    }
  }
  return types::kNoAgent;
}

AgentId SeedRun::Pick(TargetRule rule, AgentId id) {
  std::vector<AgentId> c;
  const AgentId leader = LeaderNow();
  for (AgentId a : ids_) {
    if (!Alive(a) || Failed(a)) continue;
    if (FitsTarget(rule, a, sim_.scenario().FindAgent(a)->role, id, leader)) c.push_back(a);
  }
  if (c.empty()) return types::kNoAgent;
  return c[std::uniform_int_distribution<std::size_t>(0, c.size() - 1)(rng_)];
}

double SeedRun::CoverageOnly(AgentId victim) const {
  const auto& mine = sim_.agent(victim).brain().coverage();
  std::vector<std::uint8_t> others = sim_.tracker().grid().bits();
  for (AgentId a : ids_) {
    if (a == victim || !sim_.Alive(a)) continue;
    const auto& b = sim_.agent(a).brain().coverage().bits();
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
}

void SeedRun::WatchLoss(AgentId victim, bool silent) {
  Watch w;
  w.victim = victim;
  w.p0 = sim_.protocol_time();
  w.detect = silent;
  // A re-allocation is owed when the victim still held uncovered cells (as it saw them); an
  // agent whose own share was done leaves nothing to hand on.
  const brain::Brain& b = sim_.agent(victim).brain();
  std::vector<AgentId> others;
  for (AgentId a : ids_) {
    if (a != victim) others.push_back(a);
  }
  w.reallocate = b.role() == types::Role::kSearch && !b.search_complete() &&
                 sim_.tracker().coverage() < 1.0 &&
                 !coordination::OrphanCells(b.allocation(), b.coverage(), others).empty();
  w.allocations = sim_.allocations().size();
  watches_.push_back(w);
  result_.metrics.coverage_lost.push_back(CoverageOnly(victim));
}

// A random minority (at least one agent) cut off with nobody else.
void SeedRun::ApplyPartition(const PlannedFault& f, double t, AppliedFault* a) {
  std::vector<AgentId> live;
  for (AgentId id : ids_) {
    if (Alive(id)) live.push_back(id);
  }
  if (live.size() < 2) {
    a->what = "partition: fewer than 2 agents alive";
    return;
  }
  std::shuffle(live.begin(), live.end(), rng_);
  const auto n = std::uniform_int_distribution<std::size_t>(1, live.size() / 2)(rng_);
  std::map<AgentId, int> group;
  a->what = "partition: {";
  for (std::size_t k = 0; k < n; ++k) {
    group[live[k]] = 1;
    a->what += (k ? "," : "") + std::to_string(live[k]);
  }
  a->what += "} cut off for " + std::to_string(std::lround(f.duration_s)) + " s";
  sim_.Partition(group);
  a->applied = true;
  ends_[t + f.duration_s].push_back([this] { sim_.Heal(); });
}

void SeedRun::ApplyToAgent(const PlannedFault& f, AgentId target, double t, AppliedFault* a) {
  a->applied = true;
  const std::string who = "agent " + std::to_string(target);
  const std::string window = std::to_string(std::lround(f.duration_s)) + " s";
  const types::FaultCommand fc = HookFault(f, target, ++fault_id_, t);
  switch (f.action) {
    case FaultAction::kKill:
      WatchLoss(target, true);
      sim_.Crash(target);
      killed_.insert(target);
      hurt_.insert(target);
      a->what = who + " killed";
      break;
    case FaultAction::kFreeze:
      WatchLoss(target, true);
      sim_.Freeze(target);
      ends_[t + f.duration_s].push_back([this, target] { sim_.Thaw(target); });
      a->what = who + " frozen for " + window;
      break;
    case FaultAction::kCrash:
      WatchLoss(target, false);
      sim_.Fail(target, "crash fault");
      killed_.insert(target);
      hurt_.insert(target);
      a->what = who + " crashed (announced)";
      break;
    case FaultAction::kMotor:
      sim_.AddFault(target, fc);
      if (f.magnitude < 0.5) {
        hurt_.insert(target);
        WatchLoss(target, false);
      }
      a->what = who + " motor " + std::to_string(f.index) + " x" + std::to_string(f.magnitude);
      break;
    case FaultAction::kBatteryDrain:
      sim_.AddFault(target, fc);
      hurt_.insert(target);
      drained_.insert(target);
      a->what = who + " battery drain x" + std::to_string(std::lround(f.magnitude));
      break;
    case FaultAction::kSensorNoise:
      sim_.AddFault(target, fc);
      a->what = who + " sensor noise x" + std::to_string(f.magnitude);
      break;
    case FaultAction::kCommsMute:
      sim_.AddFault(target, fc);
      WatchLoss(target, true);
      a->what = who + " radio silent for " + window;
      break;
    case FaultAction::kPartition:
    case FaultAction::kGroundStation:
      break;
  }
}

void SeedRun::Apply(const PlannedFault& f) {
  AppliedFault a;
  a.fault = f;
  const double t = sim_.mission_time();
  if (f.action == FaultAction::kPartition) {
    ApplyPartition(f, t, &a);
  } else if (f.action == FaultAction::kGroundStation) {
    sim_.CrashGroundStation();
    ends_[t + f.duration_s].push_back([this] { sim_.RestartGroundStation(); });
    a.applied = true;
    a.what = "ground station killed, restarted after " + std::to_string(std::lround(f.duration_s)) +
             " s";
  } else {
    a.target = Pick(f.target, f.id);
    if (a.target == types::kNoAgent) {
      a.what = std::string(ToString(f.action)) + ": no agent fits '" + ToString(f.target) + "'";
    } else {
      ApplyToAgent(f, a.target, t, &a);
    }
  }
  result_.faults.push_back(a);
}

void SeedRun::Violate(Invariant inv, const std::string& detail) {
  // One of each invariant per run is enough to fail it; the first says the most.
  for (const auto& v : result_.violations) {
    if (v.invariant == inv) return;
  }
  result_.violations.push_back({inv, detail, sim_.mission_time()});
}

void SeedRun::FaultsDue(double t) {
  const std::vector<PlannedFault>& plan = drawn_.faults;
  while (next_ < plan.size() && plan[next_].at_s <= t) Apply(plan[next_++]);
  while (!ends_.empty() && ends_.begin()->first <= t) {
    for (auto& f : ends_.begin()->second) f();
    ends_.erase(ends_.begin());
  }
}

SeedRun::Reach SeedRun::ReachNow() {
  Reach r;
  for (AgentId id : ids_) {
    if (Alive(id) && !Failed(id) && !sim_.agent(id).CommsMuted(sim_.mission_time())) {
      r.live.push_back(id);
    }
  }
  // The electorate: every agent but those that announced their failure (a silent one may be
  // alive behind a partition, so it stays). A quorum is more than half of it.
  std::size_t electorate = 0;
  for (AgentId id : ids_) electorate += !Failed(id);  // a dead agent keeps its last mode
  for (AgentId a : r.live) {
    std::vector<AgentId> g;
    for (AgentId b : r.live) {
      if (sim_.network().Connected(a, b)) g.push_back(b);
    }
    if (2 * g.size() > electorate) {
      r.majority = g;
      break;
    }
  }
  return r;
}

// The connected majority of the live agents has a leader, which most of them follow, again
// within the bound of losing one.
void SeedRun::CheckLeader(const Reach& reach, double p) {
  if (reach.majority.empty()) {
    leaderless_since_ = -1.0;  // no quorum connected: nothing is owed
    return;
  }
  bool led = false;
  for (AgentId l : reach.majority) {
    if (sim_.agent(l).brain().election().role() != coordination::ElectionRole::kLeader) continue;
    std::size_t follow = 0;
    for (AgentId m : reach.majority) follow += sim_.agent(m).brain().election().leader() == l;
    led = led || 2 * follow > reach.majority.size();
  }
  const double bound = campaign_.bounds.leader_within_s;
  if (led) {
    if (leaderless_since_ >= 0.0 && had_leader_) {
      result_.metrics.elect_s.push_back(p - leaderless_since_);
    }
    leaderless_since_ = -1.0;
    had_leader_ = true;
  } else if (leaderless_since_ < 0.0) {
    leaderless_since_ = p;
  } else if (had_leader_ && p - leaderless_since_ > bound) {
    Violate(Invariant::kLeaderWithinBound,
            "a connected majority of " + std::to_string(reach.majority.size()) +
                " agents without a leader for more than " + std::to_string(bound) + " s");
  }
}

// The failure known to every connected peer: true once nothing is left to detect.
bool SeedRun::DetectionOver(Watch* w, const Reach& reach, double p) {
  if (!w->detect) return true;
  bool all = true;
  for (AgentId m : reach.live) {
    const AgentId anchor = reach.majority.empty() ? m : reach.majority[0];
    if (m == w->victim || !sim_.network().Connected(m, anchor)) continue;
    const auto& members = sim_.agent(m).brain().membership().members();
    const auto mi = members.find(w->victim);
    all = all && mi != members.end() &&
          (mi->second.status == coordination::MemberStatus::kLost ||
           mi->second.status == coordination::MemberStatus::kFailed);
  }
  if (all) {
    result_.metrics.detect_s.push_back(p - w->p0);
    w->detect = false;
  }
  // A thawed or unmuted agent back before everyone noticed: nothing left to detect.
  if (Back(w->victim)) w->detect = false;
  return !w->detect;
}

bool SeedRun::Back(AgentId id) const {
  return !killed_.count(id) && Alive(id) && !sim_.agent(id).CommsMuted(sim_.mission_time());
}

// The area re-allocated: an allocation without the victim. True once nothing is owed.
bool SeedRun::ReallocationOver(Watch* w, const Reach& reach, double last_p, double p) {
  if (!w->reallocate) return true;
  if (!reach.majority.empty()) w->with_quorum_s += p - last_p;
  const auto& allocs = sim_.allocations();
  for (std::size_t k = w->allocations; k < allocs.size() && w->reallocate; ++k) {
    const bool without = std::none_of(allocs[k].assignments.begin(), allocs[k].assignments.end(),
                                      [&](const auto& as) { return as.agent_id == w->victim; });
    if (without) {
      result_.metrics.reallocate_s.push_back(p - w->p0);
      result_.metrics.reallocate_with_quorum_s.push_back(w->with_quorum_s);
      w->reallocate = false;
    }
  }
  w->allocations = allocs.size();
  if (sim_.tracker().coverage() >= 1.0) w->reallocate = false;  // nothing left to give
  if (!w->reallocate) return true;
  // Back with the swarm and searching before a re-allocation was owed (a freeze, a mute or a
  // cut shorter than the detection and the orphans' persistence): its area is its own again.
  // (A later allocation that happened to leave it out was counted as this one's: 1.0-1.7 s
  // in 8 of 1000 seeds of mixed_small, all after a short freeze or mute.)
  const types::Mode mode = sim_.agent(w->victim).brain().mode();
  const bool searching = mode == types::Mode::kSearch || mode == types::Mode::kTransit;
  const bool with_them =
      std::find(reach.majority.begin(), reach.majority.end(), w->victim) != reach.majority.end();
  if (Back(w->victim) && !Failed(w->victim) && searching && with_them) w->reallocate = false;
  return !w->reallocate;
}

void SeedRun::CheckRecovery(const Reach& reach, double last_p, double p) {
  for (auto it = watches_.begin(); it != watches_.end();) {
    const bool detected = DetectionOver(&*it, reach, p);
    const bool reallocated = ReallocationOver(&*it, reach, last_p, p);
    it = detected && reallocated ? watches_.erase(it) : it + 1;
  }
}

void SeedRun::CheckLeadersAndSeparation() {
  for (const auto& [term, leaders] : sim_.leaders_by_term()) {
    if (leaders.size() > 1) {
      std::string who;
      for (AgentId l : leaders) who += (who.empty() ? "" : ", ") + std::to_string(l);
      Violate(Invariant::kOneLeaderPerTerm, "term " + std::to_string(term) + " had leaders " + who);
    }
  }
  if (sim_.partition_violations() > 0) {
    Violate(Invariant::kCellsHeld,
            std::to_string(sim_.partition_violations()) +
                " allocation(s) did not hold every uncovered cell exactly once");
  }
  if (sim_.min_separation_m() < campaign_.bounds.min_separation_m) {
    const auto& c = sim_.closest();
    auto at = [](const Eigen::Vector3d& q) {
      return "(" + std::to_string(q.x()) + ", " + std::to_string(q.y()) + ", " +
             std::to_string(q.z()) + ")";
    };
    Violate(Invariant::kNoCollision,
            "agents " + std::to_string(c.a) + " (" + types::ToString(c.mode_a) + ") and " +
                std::to_string(c.b) + " (" + types::ToString(c.mode_b) + ") came within " +
                std::to_string(sim_.min_separation_m()) + " m at " +
                std::to_string(std::lround(c.mission_time_s)) + " s, at " + at(c.p_a) + " and " +
                at(c.p_b));
  }
  for (AgentId id : ids_) {
    if (!sim_.Alive(id) || hurt_.count(id)) continue;
    if (sim_.agent(id).View().crashed) {
      Violate(Invariant::kNoCollision, "agent " + std::to_string(id) + " hit the terrain unharmed");
    }
  }
}

// Every report an agent still holds reached the ground station (counted once, by id).
void SeedRun::CheckDelivered() {
  if (!sim_.GroundStationUp()) return;
  for (AgentId id : ids_) {
    if (!sim_.Alive(id)) continue;
    for (const auto& [did, d] : sim_.agent(id).brain().detections()) {
      // Delivered, or its survivor reached the ground station in another report (of an
      // agent that saw it after the first reporter died with its report unsent).
      bool known = sim_.tracker().detections().count(did) > 0;
      for (const auto& [gid, g] : sim_.tracker().detections()) {
        known = known || (g.p_W.head<2>() - d.p_W.head<2>()).norm() <= 15.0;
      }
      if (!known) {
        Violate(Invariant::kDetectionDelivered,
                "report " + std::to_string(did) + " (made at " +
                    std::to_string(std::lround(d.mission_time_s)) + " s) held by agent " +
                    std::to_string(id) + " (" + types::ToString(sim_.agent(id).brain().mode()) +
                    ") never reached the ground station");
      }
    }
  }
}

// The mission completes while an able searcher survives.
void SeedRun::CheckCompleted() {
  bool able = false;
  for (AgentId id : ids_) {
    const auto& spec = *sim_.scenario().FindAgent(id);
    able = able || (spec.role == types::Role::kSearch && sim_.Alive(id) && !Failed(id) &&
                    !drained_.count(id) && !hurt_.count(id));
  }
  result_.completed = sim_.tracker().MissionComplete();
  if (able && !result_.completed) {
    Violate(Invariant::kMissionCompletes, "not complete at " + std::to_string(sim_.mission_time()) +
                                              " s with an able searcher alive (coverage " +
                                              std::to_string(sim_.tracker().coverage()) + ")");
  }
}

void SeedRun::Summarise() {
  const auto& tracker = sim_.tracker();
  result_.mission_time_s = sim_.mission_time();
  result_.coverage = tracker.coverage();
  result_.survivors_found = tracker.TrueSurvivorsFound();
  result_.survivors_rescued = tracker.TrueSurvivorsRescued();
  result_.search_s = tracker.search_complete_s().value_or(-1.0);
  result_.min_separation_m = sim_.min_separation_m();
  result_.outcome = ToString(
      ledger::Judge(sim_.scenario(), tracker, {result_.completed, sim_.mission_time(), true})
          .outcome);
  result_.metrics.duplicate_survivor_reports =
      static_cast<int>(tracker.detections().size()) - tracker.SurvivorsReported();
}

RunResult SeedRun::Run() {
  while (sim_.mission_time() < max_t_) {
    FaultsDue(sim_.mission_time());
    const double last_p = sim_.protocol_time();
    sim_.Step();
    const double p = sim_.protocol_time();
    const Reach reach = ReachNow();
    CheckLeader(reach, p);
    CheckRecovery(reach, last_p, p);
    if (sim_.tracker().MissionComplete() && next_ >= drawn_.faults.size() && ends_.empty()) break;
  }
  // Windows still open at the end close now, so the final checks see the swarm whole.
  for (auto& [at, fs] : ends_) {
    for (auto& f : fs) f();
  }
  CheckLeadersAndSeparation();
  CheckDelivered();
  CheckCompleted();
  Summarise();
  return result_;
}

}  // namespace swarm::campaign
