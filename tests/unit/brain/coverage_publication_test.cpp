// What a searcher's brain publishes of its coverage: windows of its own new sweeps, snapshots
// each republish period and when a member or a leader is new, nothing for what it merged.
#include <gtest/gtest.h>

#include "support/fixtures.hpp"
#include "swarm/brain/brain.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/planning/geometry.hpp"

namespace swarm::brain {
namespace {

mission::Scenario Load(const std::string& name) { return testing::TestScenario(name); }

std::vector<types::CoverageState> Tick(Brain* b, double t) {
  Outbox out;
  VehicleView v;
  b->Tick(v, t, &out);
  return out.coverage;
}

// Looks that cannot miss, as many as a report needs (min_sightings): they sweep what they hold.
void Look(Brain* b, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double t) {
  Outbox out;
  for (int k = 0; k < BrainParams{}.min_sightings; ++k) {
    b->OnLook(planning::Rectangle(lo, hi), {}, planning::DetectionRates{0.0, 0.0, false}, t, &out);
  }
}

types::AgentState Idle(types::AgentId id,
                       std::uint32_t seq,
                       std::uint32_t term = 0,
                       types::AgentId leader = types::kNoAgent);

// Agent id's state searching at 50 m above p: where its camera was.
types::AgentState Above(types::AgentId id, std::uint32_t seq, const Eigen::Vector2d& p, double t) {
  return testing::StateOf(id)
      .Incarnation(1)
      .Seq(seq)
      .Mode(types::Mode::kSearch)
      .At({p.x(), p.y(), 50.0})
      .Time(t);
}

TEST(CoveragePublication, WindowsOfOwnSweepsSnapshotsOfEverythingEachRepublishPeriod) {
  auto sc = Load("small_3.yaml");
  sc.time_scale = 1.0;  // protocol time is mission time
  BrainParams params;
  Brain a(sc, sc.agents[0].id, 1, params, 1), b(sc, sc.agents[1].id, 1, params, 2);
  // Past the first republish: nothing swept yet, so nothing to say.
  EXPECT_TRUE(Tick(&a, 0.05).empty());
  EXPECT_TRUE(Tick(&a, 1.1).empty()) << "an empty grid is not published";
  EXPECT_TRUE(Tick(&b, 0.05).empty());
  EXPECT_TRUE(Tick(&b, 1.1).empty());

  const Eigen::Vector2d o = a.coverage().origin_W();
  // b hears where a flies: the cells a's camera can have seen are the ones b believes.
  Outbox heard;
  b.OnState(Above(sc.agents[0].id, 1, o + Eigen::Vector2d(20, 20), 1.15), 1.15, &heard);
  Look(&a, o, o + Eigen::Vector2d(40, 40), 1.15);
  auto sent = Tick(&a, 1.35);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_FALSE(sent[0].IsSnapshot());
  EXPECT_LT(sent[0].swept_bits.size(), a.coverage().bits().size() / 4);
  b.OnCoverage(sent[0], 1.36);
  EXPECT_EQ(b.coverage().bits(), a.coverage().bits()) << "the window carries every new cell";
  EXPECT_TRUE(Tick(&b, 1.37).empty()) << "what b merged is not b's to repeat at once";
  EXPECT_TRUE(Tick(&a, 1.6).empty()) << "nothing new: nothing sent before the republish";

  // A window that b misses: b holds it after a's next snapshot, within a republish period.
  b.OnState(Above(sc.agents[0].id, 2, o + Eigen::Vector2d(120, 20), 1.7), 1.7, &heard);
  Look(&a, o + Eigen::Vector2d(100, 0), o + Eigen::Vector2d(140, 40), 1.7);
  sent = Tick(&a, 1.8);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_FALSE(sent[0].IsSnapshot());
  EXPECT_NE(b.coverage().bits(), a.coverage().bits());
  sent = Tick(&a, 2.25);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_TRUE(sent[0].IsSnapshot()) << "one republish period after the last";
  b.OnCoverage(sent[0], 2.26);
  EXPECT_EQ(b.coverage().bits(), a.coverage().bits());
  EXPECT_GT(sent[0].seq, 0u);

  // A member new to a follower: the follower leaves it to the leader's snapshot.
  Outbox out;
  a.OnState(Idle(sc.agents[2].id, 1), 2.5, &out);
  EXPECT_TRUE(Tick(&a, 2.55).empty()) << "a follows nobody's lead: not its snapshot to send";
}

// An agent's state on the ground, following `leader` in `term`.
types::AgentState Idle(types::AgentId id,
                       std::uint32_t seq,
                       std::uint32_t term,
                       types::AgentId leader) {
  return testing::StateOf(id)
      .Incarnation(1)
      .Seq(seq)
      .Mode(types::Mode::kIdle)
      .Term(term)
      .Leader(leader);
}

TEST(CoveragePublication, ANewMemberGetsTheLeadersSnapshotAtOnce) {
  auto sc = Load("small_3.yaml");
  sc.time_scale = 1.0;
  Brain a(sc, sc.agents[0].id, 1, BrainParams{}, 1);
  const types::AgentId b = sc.agents[1].id, newcomer = sc.agents[2].id;
  // a campaigns; b (heard through its states) grants every pre-vote and vote: a leads.
  double t = 0.0;
  std::uint32_t seq = 0;
  for (; t < 20.0 && a.election().leader() != sc.agents[0].id; t += 0.01) {
    Outbox out;
    if (t >= 0.1 * seq) a.OnState(Idle(b, ++seq), t, &out);
    a.Tick(VehicleView{}, t, &out);
    for (const auto& m : out.election) {
      if (m.kind != types::ElectionKind::kPreVote && m.kind != types::ElectionKind::kRequestVote) {
        continue;
      }
      types::ElectionMessage r;
      r.sender_id = b;
      r.kind = m.kind == types::ElectionKind::kPreVote ? types::ElectionKind::kPreVoteReply
                                                       : types::ElectionKind::kVote;
      r.term = m.term;
      r.candidate_id = m.candidate_id;
      r.granted = true;
      Outbox ignored;
      a.OnElection(r, t, &ignored);
    }
  }
  const types::AgentId self = sc.agents[0].id;
  ASSERT_EQ(a.election().leader(), self) << "a was never elected";
  const Eigen::Vector2d o = a.coverage().origin_W();
  Look(&a, o, o + Eigen::Vector2d(40, 40), t);
  // b follows; a publishes its snapshot each republish period. Find when one went out.
  auto tick = [&](double at) {
    Outbox out;
    if (at >= 0.1 * seq) a.OnState(Idle(b, ++seq, a.election().term(), self), at, &out);
    return Tick(&a, at);
  };
  double republished = -1.0;
  for (int snapshots = 0; t < 30.0 && snapshots < 2; t += 0.01) {
    for (const auto& c : tick(t)) {
      if (c.IsSnapshot()) ++snapshots, republished = t;
    }
  }
  ASSERT_GT(republished, 0.0) << "no periodic snapshot";
  ASSERT_EQ(a.election().leader(), self);
  // Quiet until the next republish, a period later: nothing new.
  for (; t < republished + 0.3; t += 0.01) EXPECT_TRUE(tick(t).empty()) << "at " << t;

  // A member new to the leader: its next sample is a snapshot, so the newcomer has the map.
  Outbox out;
  a.OnState(Idle(newcomer, 1, a.election().term(), self), t, &out);
  std::vector<types::CoverageState> sent;
  for (; t < republished + 0.6 && sent.empty(); t += 0.01) sent = tick(t);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_TRUE(sent[0].IsSnapshot());
}

// A snapshot from `agent` claiming every cell of b's grid.
types::CoverageState EveryCell(const Brain& b, types::AgentId agent) {
  types::CoverageState all;
  all.agent_id = agent;
  all.cols = static_cast<std::uint32_t>(b.coverage().cols());
  all.rows = static_cast<std::uint32_t>(b.coverage().rows());
  all.cell_size_m = b.coverage().cell_m();
  all.origin_W = b.coverage().origin_W();
  all.swept_bits.assign(b.coverage().bits().size(), 0xff);
  return all;
}

TEST(CoveragePublication, AForgedFullGridIsHeldBackUntilTheLeaderOrASecondAgentConfirmsIt) {
  auto sc = Load("small_3.yaml");
  sc.time_scale = 1.0;
  const types::AgentId self = sc.agents[0].id, forger = sc.agents[1].id, third = sc.agents[2].id;
  Brain b(sc, self, 1, BrainParams{}, 1);
  // Given two peers flying at one corner of the area, one of which sends a snapshot claiming
  // every cell
  const Eigen::Vector2d o = b.coverage().origin_W();
  Outbox out;
  b.OnState(Above(forger, 1, o + Eigen::Vector2d(20, 20), 10.0), 10.0, &out);
  b.OnState(Above(third, 1, o + Eigen::Vector2d(20, 25), 10.0), 10.0, &out);
  types::CoverageState all = EveryCell(b, forger);
  b.OnCoverage(all, 10.1);
  // Then only the cells its camera could have seen from there count: the search goes on
  EXPECT_GT(b.coverage().CoveredFraction(), 0.0);
  EXPECT_LT(b.coverage().CoveredFraction(), 0.2);
  EXPECT_GT(b.implausible_coverage_held(), 0u);
  EXPECT_GT(b.implausible_coverage_claims(), 0u);
  // and the operator hears of it once, on swarm/event
  Outbox ticked;
  b.Tick(VehicleView{}, 11.5, &ticked);
  int said = 0;
  for (const auto& e : ticked.event) said += e.code == "coverage_implausible";
  EXPECT_EQ(said, 1);
  // And the same claim again from the same agent changes nothing
  const double before = b.coverage().CoveredFraction();
  b.OnCoverage(all, 11.6);
  EXPECT_EQ(b.coverage().CoveredFraction(), before);
  // But a second agent that claims them too confirms them (a late joiner learns what was swept
  // before it heard anyone)
  all.agent_id = third;
  b.OnCoverage(all, 11.7);
  EXPECT_DOUBLE_EQ(b.coverage().CoveredFraction(), 1.0);
  EXPECT_EQ(b.implausible_coverage_held(), 0u);
}

TEST(CoveragePublication, TheOnlyOtherSearcherAliveIsBelievedThereIsNoOneElseToConfirm) {
  // A restarted agent whose one surviving peer swept the area before it heard anyone.
  auto sc = Load("small_3.yaml");
  sc.time_scale = 1.0;
  const types::AgentId self = sc.agents[0].id, survivor = sc.agents[1].id;
  Brain b(sc, self, 2, BrainParams{}, 1);
  const Eigen::Vector2d o = b.coverage().origin_W();
  Outbox out;
  b.OnState(Above(survivor, 900, o + Eigen::Vector2d(20, 20), 500.0), 500.0, &out);
  types::CoverageState all = EveryCell(b, survivor);
  b.OnCoverage(all, 500.1);
  EXPECT_DOUBLE_EQ(b.coverage().CoveredFraction(), 1.0);
  EXPECT_EQ(b.implausible_coverage_claims(), 0u);
}

}  // namespace
}  // namespace swarm::brain
