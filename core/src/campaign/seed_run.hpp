// One seed of a fault campaign flown in simulation: the seed's faults applied as the mission
// time reaches them (and their windows closed), the leader invariant and the recovery figures
// checked at every step, the end-of-run invariants judged once the mission is over.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "swarm/campaign/campaign.hpp"

namespace swarm::campaign {

class SeedRun {
 public:
  SeedRun(const mission::Scenario& scenario,
          const Campaign& campaign,
          std::uint64_t seed,
          const sim::MissionSimParams& base);
  RunResult Run();

 private:
  // What the run keeps about a fault until its recovery is measured.
  struct Watch {
    types::AgentId victim = types::kNoAgent;
    double p0 = 0.0;          // protocol time of the fault
    bool detect = false;      // silent: wait for every connected peer to know
    bool reallocate = false;  // a searcher with cells left: wait for an allocation without it
    std::size_t allocations = 0;
    double with_quorum_s = 0.0;  // of the wait, the time a quorum was connected
  };
  // Who can act now: the live agents (not failed, muted or frozen), and the first connected
  // group of them that is a quorum of the electorate (empty when none is).
  struct Reach {
    std::vector<types::AgentId> live;
    std::vector<types::AgentId> majority;
  };

  static sim::MissionSimParams Network(const sim::MissionSimParams& base,
                                       const NetworkFaults& nf,
                                       const DrawnRun& drawn);
  bool Alive(types::AgentId id) const;
  /// Not killed, not frozen, its radio on: back with the swarm after a fault that ends.
  bool Back(types::AgentId id) const;
  bool Failed(types::AgentId id) const;
  types::AgentId LeaderNow() const;
  types::AgentId Pick(TargetRule rule, types::AgentId id);
  /// The area fraction only `victim` has swept (lost with it, to be swept again).
  double CoverageOnly(types::AgentId victim) const;
  void WatchLoss(types::AgentId victim, bool silent);
  void Apply(const PlannedFault& f);
  void ApplyPartition(const PlannedFault& f, double t, AppliedFault* a);
  void ApplyToAgent(const PlannedFault& f, types::AgentId target, double t, AppliedFault* a);
  void Violate(Invariant inv, const std::string& detail);
  /// Faults due and windows over at mission time t.
  void FaultsDue(double t);
  Reach ReachNow();
  void CheckLeader(const Reach& reach, double p);
  void CheckRecovery(const Reach& reach, double last_p, double p);
  bool DetectionOver(Watch* w, const Reach& reach, double p);
  bool ReallocationOver(Watch* w, const Reach& reach, double last_p, double p);
  // The invariants at the end.
  void CheckLeadersAndSeparation();
  void CheckDelivered();
  void CheckCompleted();
  void Summarise();

  const Campaign& campaign_;
  double max_t_;  // mission time the run may take
  RunResult result_;
  DrawnRun drawn_;
  std::mt19937_64 rng_;  // targets, partitions
  sim::MissionSim sim_;
  std::vector<types::AgentId> ids_;
  std::set<types::AgentId> killed_;   // dead for good (kill, or a crash fault)
  std::set<types::AgentId> hurt_;     // may come down by the fault (motor, drain, crash, kill)
  std::set<types::AgentId> drained_;  // a battery fault: not an able searcher any more
  std::map<double, std::vector<std::function<void()>>> ends_;  // mission time -> restore
  std::vector<Watch> watches_;
  std::uint64_t fault_id_ = 0;
  std::size_t next_ = 0;            // the next fault of the plan
  double leaderless_since_ = -1.0;  // protocol time; negative: not leaderless
  bool had_leader_ = false;
};

}  // namespace swarm::campaign
