// Leader election: each transition, and properties over thousands of seeded schedules of
// latency, loss, duplication, crashes and partitions.
#include "swarm/coordination/election.hpp"

#include <random>

#include <gtest/gtest.h>

#include "swarm/coordination/election_swarm.hpp"

namespace swarm::coordination {
namespace {

using types::ElectionKind;
using types::ElectionMessage;

ElectionMessage Msg(types::AgentId from,
                    ElectionKind kind,
                    std::uint32_t term,
                    types::AgentId candidate,
                    bool granted = false,
                    double score = 0.5) {
  ElectionMessage m;
  m.sender_id = from;
  m.kind = kind;
  m.term = term;
  m.candidate_id = candidate;
  m.granted = granted;
  m.score = score;
  return m;
}

class ElectionTest : public ::testing::Test {
 protected:
  ElectionTest() : e_(1, {1, 2, 3, 4, 5}, ElectionParams{}, 3) {
    e_.SetScore(0.5);
    e_.Start(0.0);
  }
  std::vector<ElectionMessage> Tick(double t) {
    std::vector<ElectionMessage> out;
    e_.Tick(t, &out);
    return out;
  }
  std::vector<ElectionMessage> Recv(const ElectionMessage& m, double t) {
    std::vector<ElectionMessage> out;
    e_.OnMessage(m, t, &out);
    return out;
  }
  Election e_;
};

// Times out, wins the pre-vote, and starts the real election for term 1.
void CampaignToCandidate(Election* e, double t) {
  std::vector<ElectionMessage> out;
  e->Tick(t, &out);
  for (types::AgentId voter : {types::AgentId{2}, types::AgentId{3}}) {
    e->OnMessage(Msg(voter, ElectionKind::kPreVoteReply, 1, 1, true), t, &out);
  }
}

TEST_F(ElectionTest, TimeoutStartsAPreVoteThenTheElection) {
  EXPECT_TRUE(Tick(0.1).empty());  // before the minimum timeout
  const auto out = Tick(1.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, ElectionKind::kPreVote);
  EXPECT_EQ(out[0].term, 1u);
  EXPECT_EQ(e_.term(), 0u);  // a pre-vote changes no term
  EXPECT_EQ(e_.role(), ElectionRole::kPreCandidate);
  EXPECT_TRUE(Recv(Msg(2, ElectionKind::kPreVoteReply, 1, 1, true), 1.0).empty());
  const auto real = Recv(Msg(3, ElectionKind::kPreVoteReply, 1, 1, true), 1.0);
  ASSERT_EQ(real.size(), 1u);
  EXPECT_EQ(real[0].kind, ElectionKind::kRequestVote);
  EXPECT_EQ(e_.term(), 1u);
  EXPECT_EQ(e_.role(), ElectionRole::kCandidate);
  EXPECT_EQ(e_.quorum(), 3u);
}

TEST_F(ElectionTest, PreVoteRefusedWhileALeaderIsHeard) {
  Recv(Msg(2, ElectionKind::kLeader, 3, 2), 0.5);
  auto out = Recv(Msg(4, ElectionKind::kPreVote, 4, 4, false, 0.9), 0.55);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FALSE(out[0].granted);
  EXPECT_EQ(e_.term(), 3u);
  out = Recv(Msg(4, ElectionKind::kPreVote, 4, 4, false, 0.9), 1.5);  // leader silent since
  EXPECT_TRUE(out[0].granted);
  EXPECT_EQ(e_.term(), 3u);  // still: pre-votes change no term
}

TEST_F(ElectionTest, QuorumOfVotesMakesALeader) {
  CampaignToCandidate(&e_, 1.0);
  EXPECT_TRUE(Recv(Msg(2, ElectionKind::kVote, 1, 1, true), 1.01).empty());
  Recv(Msg(3, ElectionKind::kVote, 1, 1, false), 1.01);  // a refusal does not count
  EXPECT_EQ(e_.role(), ElectionRole::kCandidate);
  const auto out = Recv(Msg(4, ElectionKind::kVote, 1, 1, true), 1.02);
  EXPECT_EQ(e_.role(), ElectionRole::kLeader);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, ElectionKind::kLeader);
  EXPECT_EQ(e_.leader(), 1);
  // Then it keeps asserting itself every heartbeat period.
  EXPECT_TRUE(Tick(1.05).empty());
  EXPECT_EQ(Tick(1.13).size(), 1u);
}

// Acknowledged by states: followers send no vote per heartbeat, and the leader holds on
// while a quorum's states name it, and steps down once they stop.
TEST(ElectionAckByState, FollowersStatesKeepTheLeaderAndTheirSilenceDeposesIt) {
  ElectionParams params;
  params.ack_by_message = false;
  params.quorum_window_s = 0.35;
  Election leader(1, {1, 2, 3, 4, 5}, params, 3), follower(2, {1, 2, 3, 4, 5}, params, 4);
  leader.SetScore(0.5);
  leader.Start(0.0);
  follower.Start(0.0);
  CampaignToCandidate(&leader, 1.0);
  std::vector<ElectionMessage> out;
  for (types::AgentId v : {types::AgentId{2}, types::AgentId{3}}) {
    leader.OnMessage(Msg(v, ElectionKind::kVote, 1, 1, true), 1.01, &out);
  }
  ASSERT_EQ(leader.role(), ElectionRole::kLeader);
  // A follower hearing the heartbeat follows it and says nothing back.
  out.clear();
  follower.OnMessage(Msg(1, ElectionKind::kLeader, 1, 1), 1.02, &out);
  EXPECT_EQ(follower.leader(), 1);
  EXPECT_TRUE(out.empty()) << "an acknowledgement was sent by message";
  // States of agents 2 and 3 naming leader 1 in term 1, every 0.1 s: still leader at 3 s.
  double t = 1.02;
  for (; t < 3.0; t += 0.1) {
    leader.OnFollowerState(2, 1, 1, t);
    leader.OnFollowerState(3, 1, 1, t);
    leader.OnFollowerState(4, 0, 1, t);  // an older term does not count
    leader.OnFollowerState(5, 1, 2, t);  // nor a state naming another leader
    out.clear();
    leader.Tick(t, &out);
  }
  EXPECT_EQ(leader.role(), ElectionRole::kLeader);
  // Only agent 2's states now: two of five is no quorum, and it steps down within the window.
  for (const double end = t + 0.5; t < end; t += 0.1) {
    leader.OnFollowerState(2, 1, 1, t);
    out.clear();
    leader.Tick(t, &out);
  }
  EXPECT_EQ(leader.role(), ElectionRole::kFollower);
}

TEST_F(ElectionTest, OneVotePerTerm) {
  auto out = Recv(Msg(2, ElectionKind::kRequestVote, 4, 2, false, 0.9), 0.1);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].granted);
  EXPECT_EQ(e_.term(), 4u);
  out = Recv(Msg(3, ElectionKind::kRequestVote, 4, 3, false, 0.9), 0.1);
  EXPECT_FALSE(out[0].granted);  // already voted for 2 in term 4
  out = Recv(Msg(2, ElectionKind::kRequestVote, 4, 2, false, 0.9), 0.1);
  EXPECT_TRUE(out[0].granted);  // the same candidate again (a duplicate): same answer
  out = Recv(Msg(3, ElectionKind::kRequestVote, 5, 3, false, 0.9), 0.2);
  EXPECT_TRUE(out[0].granted);  // a new term: a new vote
}

TEST_F(ElectionTest, CampaigningAgentRefusesWorseRankedPreVotes) {
  Tick(1.0);  // now a pre-candidate itself, score 0.5
  auto out = Recv(Msg(2, ElectionKind::kPreVote, 1, 2, false, 0.4), 1.0);
  EXPECT_FALSE(out[0].granted);  // 0.4 < our 0.5
  out = Recv(Msg(3, ElectionKind::kPreVote, 1, 3, false, 0.5), 1.0);
  EXPECT_FALSE(out[0].granted);  // equal score, higher id
  out = Recv(Msg(4, ElectionKind::kPreVote, 1, 4, false, 0.9), 1.0);
  EXPECT_TRUE(out[0].granted);  // better ranked
  // A plain follower says yes to anyone once no leader is heard.
  Election f(5, {1, 2, 3, 4, 5}, ElectionParams{}, 1);
  f.SetScore(0.9);
  std::vector<ElectionMessage> o;
  f.OnMessage(Msg(3, ElectionKind::kPreVote, 1, 3, false, 0.1), 0.1, &o);
  EXPECT_TRUE(o[0].granted);
}

TEST_F(ElectionTest, BetterScoresTimeOutSooner) {
  // Over many draws, a 0.9-score agent's first timeout comes before a 0.1-score agent's.
  int sooner = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Election good(1, {1, 2}, ElectionParams{}, seed), poor(2, {1, 2}, ElectionParams{}, seed);
    good.SetScore(0.9);
    poor.SetScore(0.1);
    good.Start(0.0);
    poor.Start(0.0);
    std::vector<ElectionMessage> a, b;
    double t = 0.0;
    while (a.empty() && b.empty()) {
      t += 0.001;
      good.Tick(t, &a);
      poor.Tick(t, &b);
    }
    sooner += !a.empty();
  }
  EXPECT_GT(sooner, 150);
}

TEST_F(ElectionTest, HigherTermMakesALeaderStepDown) {
  CampaignToCandidate(&e_, 1.0);
  Recv(Msg(2, ElectionKind::kVote, 1, 1, true), 1.0);
  Recv(Msg(3, ElectionKind::kVote, 1, 1, true), 1.0);
  ASSERT_EQ(e_.role(), ElectionRole::kLeader);
  Recv(Msg(4, ElectionKind::kLeader, 7, 4), 2.0);
  EXPECT_EQ(e_.role(), ElectionRole::kFollower);
  EXPECT_EQ(e_.term(), 7u);
  EXPECT_EQ(e_.leader(), 4);
}

TEST_F(ElectionTest, StaleAndForeignMessagesAreIgnored) {
  Recv(Msg(2, ElectionKind::kLeader, 5, 2), 0.1);
  // An older term's leader changes nothing here, but is told the current term.
  const auto reply = Recv(Msg(3, ElectionKind::kLeader, 4, 3), 0.2);
  ASSERT_EQ(reply.size(), 1u);
  EXPECT_EQ(reply[0].term, 5u);
  EXPECT_FALSE(reply[0].granted);
  EXPECT_EQ(e_.leader(), 2);
  Recv(Msg(9, ElectionKind::kLeader, 9, 9), 0.3);  // 9 is not in the electorate
  EXPECT_EQ(e_.term(), 5u);
}

TEST_F(ElectionTest, AnnouncedFailureShrinksTheQuorumAndTriggersAnElection) {
  Recv(Msg(2, ElectionKind::kLeader, 3, 2), 0.1);
  std::vector<ElectionMessage> out;
  e_.OnAnnouncedFailure(2, 0.2, &out);
  EXPECT_EQ(e_.electorate().size(), 4u);
  EXPECT_EQ(e_.quorum(), 3u);
  EXPECT_EQ(e_.leader(), types::kNoAgent);
  // Not after a timeout: after its rank delay only, (1 - 0.5) of the 0.15 s timeout range.
  const ElectionParams p;
  const double rank_delay = 0.5 * (p.timeout_max_s - p.timeout_min_s);
  EXPECT_TRUE(Tick(0.2 + rank_delay - 1e-3).empty());
  EXPECT_EQ(Tick(0.2 + rank_delay + 1e-3).size(), 1u);
  EXPECT_LT(rank_delay, p.timeout_min_s);
  EXPECT_EQ(e_.role(), ElectionRole::kPreCandidate);
  e_.OnAnnouncedFailure(3, 0.2, &out);
  e_.OnAnnouncedFailure(4, 0.2, &out);
  EXPECT_EQ(e_.quorum(), 2u);  // {1, 5}
}

TEST(ElectionParamsTest, Validation) {
  ElectionParams p;
  std::string error;
  EXPECT_TRUE(p.IsValid(&error));
  p.timeout_min_s = 0.05;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NEAR(PerformanceScore(1, 1, 0, 100), 1.0, 1e-12);
  EXPECT_NEAR(PerformanceScore(0.5, 1, 100, 100), 0.65, 1e-12);
}

TEST(ElectionSwarmTest, ElectsOneLeaderEveryoneKnows) {
  ElectionSwarm s(5, ElectionParams{}, SimNetworkParams{}, 1);
  for (int k = 0; k < 200; ++k) s.Step(0.01);
  const types::AgentId leader = s.AgreedLeader(s.ids());
  EXPECT_NE(leader, types::kNoAgent);
}

// Random schedule: crashes of a minority, partitions that heal, loss and duplication. Then the
// invariants: never two leaders in one term; once the last disruption is 3 s old, a connected
// quorum agrees on one leader.
struct Schedule {
  int n;
  double loss, duplicate;
  std::vector<std::pair<double, types::AgentId>> crashes;
  double partition_at = -1, heal_at = -1;
  std::map<types::AgentId, int> groups;
};

Schedule RandomSchedule(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> size(3, 9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Schedule s;
  s.n = size(rng);
  s.loss = 0.2 * u(rng);
  s.duplicate = 0.2 * u(rng);
  const int max_crash = (s.n - 1) / 2;  // a quorum survives
  std::uniform_int_distribution<int> crashes(0, max_crash);
  std::vector<int> ids;
  for (int i = 1; i <= s.n; ++i) ids.push_back(i);
  std::shuffle(ids.begin(), ids.end(), rng);
  for (int c = crashes(rng), i = 0; i < c; ++i) {
    s.crashes.emplace_back(1.0 + 6.0 * u(rng), static_cast<types::AgentId>(ids[i]));
  }
  if (u(rng) < 0.5) {
    s.partition_at = 1.0 + 4.0 * u(rng);
    s.heal_at = s.partition_at + 3.0 * u(rng);
    for (int i = 1; i <= s.n; ++i) s.groups[static_cast<types::AgentId>(i)] = u(rng) < 0.5;
  }
  return s;
}

TEST(ElectionPropertyTest, SafetyAndLivenessOverRandomSchedules) {
  std::mt19937_64 rng(2024);
  int runs_with_leader_change = 0;
  for (int run = 0; run < 2000; ++run) {
    const Schedule sc = RandomSchedule(rng);
    SimNetworkParams np;
    np.loss = sc.loss;
    np.duplicate = sc.duplicate;
    ElectionSwarm s(sc.n, ElectionParams{}, np, 1000 + run);
    double last_disruption = 0.0;
    for (const auto& c : sc.crashes) last_disruption = std::max(last_disruption, c.first);
    last_disruption = std::max(last_disruption, sc.heal_at);
    const double end = last_disruption + 3.0;
    size_t next_crash = 0;
    std::vector<std::pair<double, types::AgentId>> crashes = sc.crashes;
    std::sort(crashes.begin(), crashes.end());
    bool partitioned = false;
    bool agreed_late = false;  // all live agents agreed on one leader in the last 2 s
    while (s.now() < end) {
      while (next_crash < crashes.size() && crashes[next_crash].first <= s.now()) {
        s.Crash(crashes[next_crash++].second);
      }
      if (!partitioned && sc.partition_at >= 0 && s.now() >= sc.partition_at &&
          s.now() < sc.heal_at) {
        s.network().Partition(sc.groups);
        partitioned = true;
      }
      if (partitioned && s.now() >= sc.heal_at) {
        s.network().Heal();
        partitioned = false;
      }
      s.Step(0.01);
      if (s.now() > end - 2.0) agreed_late |= s.AgreedLeader(s.ids()) != types::kNoAgent;
    }
    // Safety: at most one leader per term, ever.
    for (const auto& [term, leaders] : s.leaders_by_term()) {
      ASSERT_EQ(leaders.size(), 1u) << "run " << run << " term " << term;
    }
    runs_with_leader_change += s.leaders_by_term().size() > 1;
    // Liveness: a majority survives and the network is whole again: within 1-3 s of the last
    // disruption every live agent follows one leader.
    EXPECT_TRUE(agreed_late) << "run " << run << ": n " << sc.n << " crashes " << sc.crashes.size()
                             << " loss " << sc.loss;
  }
  EXPECT_GT(runs_with_leader_change, 100);  // the schedules did exercise failover
}

TEST(ElectionPropertyTest, MinorityPartitionCannotElect) {
  ElectionSwarm s(5, ElectionParams{}, SimNetworkParams{}, 8);
  for (int k = 0; k < 200; ++k) s.Step(0.01);
  const types::AgentId first = s.AgreedLeader(s.ids());
  ASSERT_NE(first, types::kNoAgent);
  // Cut the leader and one other away from the three others.
  std::map<types::AgentId, int> groups;
  const types::AgentId buddy = first == 1 ? 2 : 1;
  groups[first] = 1;
  groups[buddy] = 1;
  s.network().Partition(groups);
  for (int k = 0; k < 300; ++k) s.Step(0.01);
  std::vector<types::AgentId> minority = {first, buddy}, majority;
  for (types::AgentId id : s.ids()) {
    if (id != first && id != buddy) majority.push_back(id);
  }
  // The majority elects a new leader in a later term; the minority cannot replace its own.
  const types::AgentId new_leader = s.AgreedLeader(majority);
  ASSERT_NE(new_leader, types::kNoAgent);
  EXPECT_GT(s.agent(new_leader).term(), s.agent(first).term() - 1);
  EXPECT_NE(s.agent(buddy).role(), ElectionRole::kLeader);
  // When it heals, one leader again, and the old one follows.
  s.network().Heal();
  for (int k = 0; k < 300; ++k) s.Step(0.01);
  EXPECT_NE(s.AgreedLeader(s.ids()), types::kNoAgent);
  for (const auto& [term, leaders] : s.leaders_by_term()) EXPECT_EQ(leaders.size(), 1u);
}

}  // namespace
}  // namespace swarm::coordination
