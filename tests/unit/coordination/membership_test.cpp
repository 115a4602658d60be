// Membership and failure detection: every transition of the state machine.
#include "swarm/coordination/membership.hpp"

#include <random>

#include <gtest/gtest.h>

namespace swarm::coordination {
namespace {

using Kind = MemberEvent::Kind;

class MembershipTest : public ::testing::Test {
 protected:
  MembershipTest() : m_(Params()) {}
  static MembershipParams Params() {
    MembershipParams p;
    p.suspect_after_s = 0.3;
    p.lost_after_s = 1.0;
    p.rejoin_after_samples = 2;
    return p;
  }
  // Feeds a heartbeat and returns the kinds of the events it caused.
  std::vector<Kind> Heard(
      types::AgentId id, uint32_t inc, uint32_t seq, double t, bool failed = false) {
    std::vector<MemberEvent> ev;
    m_.OnHeard(id, inc, seq, failed, t, &ev);
    return Kinds(ev);
  }
  std::vector<Kind> Tick(double t) {
    std::vector<MemberEvent> ev;
    m_.Tick(t, &ev);
    return Kinds(ev);
  }
  static std::vector<Kind> Kinds(const std::vector<MemberEvent>& ev) {
    std::vector<Kind> k;
    for (const auto& e : ev) k.push_back(e.kind);
    return k;
  }
  MemberStatus Status(types::AgentId id) const { return m_.members().at(id).status; }

  Membership m_;
};

TEST_F(MembershipTest, FirstHeartbeatJoins) {
  EXPECT_EQ(Heard(1, 7, 1, 0.0), std::vector<Kind>{Kind::kJoined});
  EXPECT_EQ(Status(1), MemberStatus::kAlive);
  EXPECT_EQ(m_.CountActive(), 1u);
}

TEST_F(MembershipTest, SilenceSuspectsThenLoses) {
  Heard(1, 7, 1, 0.0);
  EXPECT_TRUE(Tick(0.29).empty());
  EXPECT_EQ(Tick(0.3), std::vector<Kind>{Kind::kSuspected});
  EXPECT_TRUE(Tick(0.9).empty());
  EXPECT_EQ(Tick(1.0), std::vector<Kind>{Kind::kLost});
  EXPECT_EQ(Status(1), MemberStatus::kLost);
  EXPECT_EQ(m_.CountActive(), 0u);
  EXPECT_TRUE(Tick(5.0).empty());  // lost once, not again
}

TEST_F(MembershipTest, LongSilenceInOneTickSuspectsAndLoses) {
  Heard(1, 7, 1, 0.0);
  EXPECT_EQ(Tick(2.0), (std::vector<Kind>{Kind::kSuspected, Kind::kLost}));
}

TEST_F(MembershipTest, SuspectedRecoversOnNextHeartbeat) {
  Heard(1, 7, 1, 0.0);
  Tick(0.5);
  EXPECT_EQ(Heard(1, 7, 2, 0.6), std::vector<Kind>{Kind::kRecovered});
  EXPECT_EQ(Status(1), MemberStatus::kAlive);
}

TEST_F(MembershipTest, LostRejoinsOnlyAfterEnoughFreshSamples) {
  Heard(1, 7, 1, 0.0);
  Tick(2.0);
  EXPECT_TRUE(Heard(1, 7, 2, 2.1).empty());  // one sample does not revive a flapping link
  EXPECT_EQ(Status(1), MemberStatus::kLost);
  EXPECT_EQ(Heard(1, 7, 3, 2.2), std::vector<Kind>{Kind::kRejoined});
  EXPECT_EQ(Status(1), MemberStatus::kAlive);
}

TEST_F(MembershipTest, StaleAndDuplicateSamplesAreIgnored) {
  Heard(1, 7, 5, 0.0);
  EXPECT_TRUE(Heard(1, 7, 5, 0.2).empty());
  EXPECT_TRUE(Heard(1, 7, 3, 0.2).empty());
  EXPECT_EQ(m_.members().at(1).stale, 2u);
  // Stale samples do not refresh the heartbeat: silence still counts from t = 0.
  EXPECT_EQ(Tick(0.3), std::vector<Kind>{Kind::kSuspected});
}

TEST_F(MembershipTest, ReplayedSampleNeverRevivesALostMember) {
  Heard(1, 7, 10, 0.0);
  Tick(2.0);
  for (uint32_t seq = 1; seq <= 10; ++seq) EXPECT_TRUE(Heard(1, 7, seq, 2.5).empty());
  EXPECT_EQ(Status(1), MemberStatus::kLost);
}

TEST_F(MembershipTest, GapsAreCounted) {
  Heard(1, 7, 1, 0.0);
  Heard(1, 7, 4, 0.1);
  EXPECT_EQ(m_.members().at(1).missed, 2u);
}

TEST_F(MembershipTest, NewIncarnationIsARestart) {
  Heard(1, 7, 50, 0.0);
  Tick(2.0);
  EXPECT_EQ(Heard(1, 8, 1, 2.5), std::vector<Kind>{Kind::kRestarted});
  EXPECT_EQ(Status(1), MemberStatus::kAlive);
}

TEST_F(MembershipTest, AnnouncedFailureLeavesAtOnce) {
  Heard(1, 7, 1, 0.0);
  EXPECT_EQ(Heard(1, 7, 2, 0.1, true), std::vector<Kind>{Kind::kFailed});
  EXPECT_EQ(Status(1), MemberStatus::kFailed);
  EXPECT_EQ(m_.CountActive(), 0u);
  EXPECT_TRUE(Heard(1, 7, 3, 0.2, true).empty());  // reported once
  EXPECT_TRUE(Tick(5.0).empty());                  // a failed member is not "lost" later
}

TEST_F(MembershipTest, FirstSampleAlreadyFailed) {
  EXPECT_EQ(Heard(2, 1, 1, 0.0, true), (std::vector<Kind>{Kind::kJoined, Kind::kFailed}));
}

TEST_F(MembershipTest, TransportLossIsImmediate) {
  Heard(1, 7, 1, 0.0);
  std::vector<MemberEvent> ev;
  m_.OnTransportLost(1, 0.05, &ev);
  EXPECT_EQ(Kinds(ev), std::vector<Kind>{Kind::kLost});
  ev.clear();
  m_.OnTransportLost(1, 0.06, &ev);  // once
  m_.OnTransportLost(9, 0.06, &ev);  // unknown member: nothing
  EXPECT_TRUE(ev.empty());
}

TEST_F(MembershipTest, ATransportLossIsSettledOnlyAfterTheSilenceThreshold) {
  Heard(1, 7, 1, 0.0);
  Heard(2, 7, 1, 0.0);
  EXPECT_TRUE(m_.LossesSettled(0.0));
  std::vector<MemberEvent> ev;
  m_.OnTransportLost(1, 0.3, &ev);
  EXPECT_FALSE(m_.LossesSettled(0.3));
  EXPECT_FALSE(m_.LossesSettled(0.99));
  EXPECT_TRUE(m_.LossesSettled(1.0)) << "silent for lost_after_s since last heard";
  // A member that was only slow is heard again before then: no loss left to settle
  Heard(2, 7, 2, 0.4);
  m_.OnTransportLost(2, 0.8, &ev);
  EXPECT_FALSE(m_.LossesSettled(1.2));
  Heard(2, 7, 3, 1.2);
  Heard(2, 7, 4, 1.3);
  EXPECT_EQ(Status(2), MemberStatus::kAlive);
  EXPECT_TRUE(m_.LossesSettled(1.3));
  // An announced failure is final at once
  Heard(2, 7, 5, 1.4, true);
  EXPECT_TRUE(m_.LossesSettled(1.4));
}

TEST_F(MembershipTest, ManyMembersRandomSchedule) {
  // Given 20 members with random heartbeat jitter, none silent longer than the suspicion
  // threshold, nobody is ever suspected.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> jitter(0.05, 0.25);
  std::vector<double> next(21, 0.0);
  std::vector<uint32_t> seq(21, 0);
  for (double t = 0.0; t < 30.0; t += 0.01) {
    for (types::AgentId id = 1; id <= 20; ++id) {
      if (t >= next[id]) {
        std::vector<MemberEvent> ev;
        m_.OnHeard(id, 1, ++seq[id], false, t, &ev);
        for (const auto& e : ev) EXPECT_EQ(e.kind, Kind::kJoined);
        next[id] = t + jitter(rng);
      }
    }
    EXPECT_TRUE(Tick(t).empty()) << "at t = " << t;
  }
  EXPECT_EQ(m_.CountActive(), 20u);
}

TEST(MembershipParamsTest, Validation) {
  MembershipParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why));
  p.lost_after_s = p.suspect_after_s;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_EQ(why, "lost_after_s must be greater than suspect_after_s");
  p = MembershipParams{};
  p.suspect_after_s = 0.0;
  EXPECT_FALSE(p.IsValid(&why));
  p = MembershipParams{};
  p.rejoin_after_samples = 0;
  EXPECT_FALSE(p.IsValid(&why));
}

}  // namespace
}  // namespace swarm::coordination
