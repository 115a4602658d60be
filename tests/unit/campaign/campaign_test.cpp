// Fault campaigns in deterministic simulation: faults applied as planned, invariants checked,
// recovery measured, and the result a function of the seed.
#include <algorithm>
#include <functional>
#include <set>

#include <gtest/gtest.h>

#include "support/fixtures.hpp"
#include "swarm/campaign/campaign.hpp"
#include "swarm/mission/scenario.hpp"

namespace swarm::campaign {
namespace {

using types::AgentId;

mission::Scenario Load(const std::string& name) { return testing::TestScenario(name); }

PlannedFault At(FaultAction a, TargetRule r, double t, double duration = 30.0) {
  PlannedFault f;
  f.action = a;
  f.target = r;
  f.at_s = t;
  f.duration_s = duration;
  return f;
}

TEST(Campaign, AKilledLeaderIsReplacedAndMeasured) {
  Campaign c;
  c.timed = {At(FaultAction::kKill, TargetRule::kLeader, 60.0)};
  const RunResult r = RunCampaignSeed(Load("small_3.yaml"), c, 1);
  ASSERT_EQ(r.faults.size(), 1u);
  EXPECT_TRUE(r.faults[0].applied);
  EXPECT_NE(r.faults[0].target, 0);
  EXPECT_TRUE(r.violations.empty())
      << ToString(r.violations[0].invariant) << ": " << r.violations[0].detail;
  EXPECT_TRUE(r.completed);
  EXPECT_DOUBLE_EQ(r.coverage, 1.0);
  ASSERT_EQ(r.metrics.detect_s.size(), 1u) << "the silent death is detected";
  EXPECT_GT(r.metrics.detect_s[0], 0.0);
  EXPECT_LT(r.metrics.detect_s[0], 3.0);
  ASSERT_FALSE(r.metrics.elect_s.empty()) << "a new leader is measured";
  EXPECT_LT(r.metrics.elect_s.back(), 3.0);
}

TEST(Campaign, AReallocationIsMeasuredOnlyWhenOneWasOwed) {
  // Searcher 1 frozen mid-search: for 10 mission s (0.2 protocol s, back before its loss is
  // detected and its cells orphaned long enough) its area stays its own, and no later
  // allocation counts as its re-allocation; for 60 s its area is re-allocated, and measured.
  auto freeze = [](double duration) {
    Campaign c;
    c.timed = {At(FaultAction::kFreeze, TargetRule::kId, 45.0, duration)};
    c.timed[0].id = 1;
    return RunCampaignSeed(Load("small_3.yaml"), c, 1);
  };
  const RunResult brief = freeze(10.0);
  ASSERT_TRUE(brief.faults[0].applied);
  EXPECT_TRUE(brief.violations.empty());
  EXPECT_TRUE(brief.metrics.reallocate_s.empty()) << brief.metrics.reallocate_s[0];
  const RunResult frozen = freeze(60.0);
  ASSERT_TRUE(frozen.faults[0].applied);
  EXPECT_TRUE(frozen.violations.empty());
  ASSERT_EQ(frozen.metrics.reallocate_with_quorum_s.size(), 1u);
  EXPECT_GT(frozen.metrics.reallocate_with_quorum_s[0], 0.3) << "after the orphans' persistence";
  EXPECT_LT(frozen.metrics.reallocate_with_quorum_s[0], 1.0);
}

TEST(Campaign, TheLastSearcherFinishesTheSearchWithoutAQuorum) {
  // Two of three die, one silently: no quorum can be formed (the silent one may be alive behind
  // a partition), so nobody can lead; the survivor takes over the orphaned cells anyway.
  Campaign c;
  c.timed = {At(FaultAction::kKill, TargetRule::kId, 40.0),
             At(FaultAction::kCrash, TargetRule::kId, 60.0)};
  c.timed[0].id = 1;
  c.timed[1].id = 2;
  const RunResult r = RunCampaignSeed(Load("small_3.yaml"), c, 2);
  EXPECT_TRUE(r.violations.empty())
      << ToString(r.violations[0].invariant) << ": " << r.violations[0].detail;
  EXPECT_TRUE(r.completed);
  EXPECT_DOUBLE_EQ(r.coverage, 1.0);
  EXPECT_EQ(r.survivors_found, 3);
}

TEST(Campaign, ALeaderBackFromSilenceHandsOutNothingStale) {
  // The leader's radio is off for a few tenths of a protocol second: the others elect a new
  // leader; the muted one found them lost meanwhile. Back on the air, it must not re-allocate
  // the area to itself, and nobody may adopt an allocation of its old term.
  const mission::Scenario scenario = Load("small_3.yaml");
  sim::MissionSim sim(scenario, sim::MissionSimParams{}, 110);
  while (sim.mission_time() < 27.6) sim.Step();
  AgentId leader = types::kNoAgent;
  for (const auto& a : scenario.agents) {
    if (sim.agent(a.id).brain().election().role() == coordination::ElectionRole::kLeader) {
      leader = a.id;
    }
  }
  ASSERT_NE(leader, types::kNoAgent);
  const std::size_t before = sim.allocations().size();
  ASSERT_TRUE(
      sim.AddFault(leader, HookFault(At(FaultAction::kCommsMute, TargetRule::kId, 27.6, 14.0),
                                     leader, 1, sim.mission_time())));
  std::uint32_t newest_term = 0;
  while (sim.mission_time() < 90.0) {
    sim.Step();
    for (const auto& a : scenario.agents) {
      if (a.id != leader) {
        newest_term = std::max(newest_term, sim.agent(a.id).brain().election().term());
      }
    }
  }
  ASSERT_GT(newest_term, 1u) << "the others elected a new leader";
  for (std::size_t k = before; k < sim.allocations().size(); ++k) {
    EXPECT_NE(sim.allocations()[k].issuer_id, leader)
        << "allocation v" << sim.allocations()[k].version << " term " << sim.allocations()[k].term
        << " from the muted leader";
  }
  for (const auto& a : scenario.agents) {
    EXPECT_TRUE(sim.agent(a.id).brain().allocation().issuer_id != leader ||
                sim.agent(a.id).brain().allocation().term >= newest_term)
        << "agent " << a.id << " follows a stale allocation";
  }
}

TEST(Campaign, EveryActionOfTheVocabularyApplies) {
  Campaign c;
  c.timed = {At(FaultAction::kFreeze, TargetRule::kFollower, 20.0, 20.0),
             At(FaultAction::kCommsMute, TargetRule::kRandom, 30.0, 10.0),
             At(FaultAction::kSensorNoise, TargetRule::kSearcher, 35.0),
             At(FaultAction::kPartition, TargetRule::kRandom, 50.0, 15.0),
             At(FaultAction::kGroundStation, TargetRule::kRandom, 70.0, 40.0),
             At(FaultAction::kMotor, TargetRule::kRandom, 80.0, 20.0),
             At(FaultAction::kBatteryDrain, TargetRule::kRandom, 90.0, 60.0)};
  c.timed[2].magnitude = 2.0;
  c.timed[5].magnitude = 0.8;  // scaled, not cut: it flies on
  c.timed[6].magnitude = 3.0;
  const RunResult r = RunCampaignSeed(Load("small_3.yaml"), c, 3);
  ASSERT_EQ(r.faults.size(), c.timed.size());
  for (const auto& f : r.faults)
    EXPECT_TRUE(f.applied) << ToString(f.fault.action) << ": " << f.what;
  EXPECT_TRUE(r.violations.empty())
      << ToString(r.violations[0].invariant) << ": " << r.violations[0].detail;
  EXPECT_TRUE(r.completed) << "the restarted ground station still sees the mission end";
}

TEST(Campaign, RandomFaultsAreAFunctionOfTheSeed) {
  Campaign c;
  c.random.count_min = 2;
  c.random.count_max = 3;
  c.random.from_s = 10.0;
  c.random.to_s = 150.0;
  c.random.actions = {FaultAction::kKill, FaultAction::kFreeze, FaultAction::kPartition};
  c.network.loss_max = 0.1;
  const auto sc = Load("small_3.yaml");
  const RunResult a = RunCampaignSeed(sc, c, 11), b = RunCampaignSeed(sc, c, 11),
                  other = RunCampaignSeed(sc, c, 12);
  ASSERT_EQ(a.faults.size(), b.faults.size());
  for (std::size_t k = 0; k < a.faults.size(); ++k) {
    EXPECT_EQ(a.faults[k].what, b.faults[k].what);
    EXPECT_EQ(a.faults[k].fault.at_s, b.faults[k].fault.at_s);
  }
  EXPECT_EQ(a.mission_time_s, b.mission_time_s);
  EXPECT_EQ(a.loss, b.loss);
  EXPECT_NE(a.loss, other.loss);
}

TEST(Campaign, AViolatedBoundIsReported) {
  // A leader bound no election can meet: the invariant must fail, naming itself.
  Campaign c;
  c.timed = {At(FaultAction::kKill, TargetRule::kLeader, 60.0)};
  c.bounds.leader_within_s = 0.01;
  const RunResult r = RunCampaignSeed(Load("small_3.yaml"), c, 1);
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations[0].invariant, Invariant::kLeaderWithinBound);
}

TEST(Campaign, NamesRoundTrip) {
  for (int k = 0; k < kFaultActions; ++k) {
    const auto a = static_cast<FaultAction>(k);
    EXPECT_EQ(FaultActionFromString(ToString(a)), a);
  }
  EXPECT_FALSE(FaultActionFromString("meteor"));
  EXPECT_EQ(TargetRuleFromString("leader"), TargetRule::kLeader);
  EXPECT_FALSE(TargetRuleFromString("everyone"));
}

// States at 10 Hz from agents 1..3, each naming the leader f(agent, t) gives.
std::vector<ObservedState> Observed(double until,
                                    const std::function<AgentId(AgentId, double)>& f,
                                    const std::set<AgentId>& silent_after_2s = {}) {
  std::vector<ObservedState> out;
  for (int i = 0; i * 0.1 <= until; ++i) {
    const double t = i * 0.1;
    for (AgentId a = 1; a <= 3; ++a) {
      if (silent_after_2s.count(a) && t > 2.0) continue;
      out.push_back({t, a, f(a, t), false});
    }
  }
  return out;
}

TEST(LeaderFromLog, AReplacedLeaderWithinTheBoundIsAShortSpell) {
  // Leader 1 killed at 2 s; 2 and 3 name nobody until 2.4 s, then 2.
  const auto states = Observed(6.0,
                               [](AgentId, double t) -> AgentId {
                                 return t < 2.0 ? 1 : t < 2.4 ? types::kNoAgent : 2;
                               },
                               {1});
  const double spell = LongestLeaderlessSpell(states, {1, 2, 3}, {{1, 2.0, 1e300}}, {});
  EXPECT_NEAR(spell, 0.4, 0.11);
}

TEST(LeaderFromLog, AQuorumWithoutALeaderIsALongSpell) {
  // Leader 1 killed at 2 s and nobody takes over: 2 of 3 within reach, a quorum, leaderless.
  const auto states = Observed(
      10.0, [](AgentId, double t) -> AgentId { return t < 2.0 ? 1 : types::kNoAgent; }, {1});
  EXPECT_GT(LongestLeaderlessSpell(states, {1, 2, 3}, {{1, 2.0, 1e300}}, {}), 6.5);
  // The dead leader still named by the others is no leader: it is out of reach.
  const auto stale = Observed(10.0, [](AgentId, double) -> AgentId { return 1; }, {1});
  EXPECT_GT(LongestLeaderlessSpell(stale, {1, 2, 3}, {{1, 2.0, 1e300}}, {}), 6.5);
}

TEST(LeaderFromLog, NothingIsOwedWithoutAQuorumOrWhileBlind) {
  const auto states = Observed(
      10.0, [](AgentId, double t) -> AgentId { return t < 2.0 ? 1 : types::kNoAgent; }, {1});
  // 1 killed and 2 frozen: 3 alone is no quorum of 3.
  EXPECT_LT(LongestLeaderlessSpell(states, {1, 2, 3}, {{1, 2.0, 1e300}, {2, 2.0, 1e300}}, {}),
            0.06);
  // 1 killed and 2 not heard by the observer any more (not known absent): 3 alone is what can
  // be judged, and it is no quorum. Unheard is not leaderless (2's last state stays fresh for
  // the staleness second, so the spell is under it).
  const auto unheard = Observed(
      10.0, [](AgentId, double t) -> AgentId { return t < 2.0 ? 1 : types::kNoAgent; }, {1, 2});
  EXPECT_LT(LongestLeaderlessSpell(unheard, {1, 2, 3}, {{1, 2.0, 1e300}}, {}), 1.0);
  // The observer down from 2 s: nothing seen, nothing judged.
  EXPECT_LT(LongestLeaderlessSpell(states, {1, 2, 3}, {{1, 2.0, 1e300}}, {{2.0, 20.0}}), 0.06);
  // An agent that announced its failure leaves the electorate: 2 and 3 leaderless are owed one.
  auto failed = states;
  for (auto& s : failed) s.failed = s.agent == 1 && s.t > 1.5;
  EXPECT_GT(LongestLeaderlessSpell(failed, {1, 2, 3}, {}, {}), 6.5);
}

TEST(Invariants, EachHasOneNameThatReadsBack) {
  std::set<std::string> names;
  for (int k = 0; k < kInvariants; ++k) {
    const auto i = static_cast<Invariant>(k);
    const std::string name = ToString(i);
    EXPECT_TRUE(names.insert(name).second) << name << " named twice";
    EXPECT_EQ(InvariantFromString(name), i) << name;
  }
  EXPECT_EQ(std::string(ToString(Invariant::kMinSeparation)), "min_separation");
  EXPECT_FALSE(InvariantFromString("no_such_invariant"));
}

}  // namespace
}  // namespace swarm::campaign
