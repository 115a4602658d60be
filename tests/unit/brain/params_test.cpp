// The brain's parameters: validation that names the field, and their fitting to a large swarm
// applied before anything is built from them (the election included).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "swarm/brain/brain.hpp"
#include "swarm/brain/params.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/physics/airframe.hpp"

namespace swarm::brain {
namespace {

// Two searchers on a flat square; comms.full_rate_agents 1, so the traffic scale is 2.
mission::Scenario TwoAgents(int full_rate_agents) {
  return mission::ParseScenario(R"(
name: two
time_scale: 1
area: {polygon_enu_m: [[0, 0], [200, 0], [200, 200], [0, 200]]}
base_enu_m: [0, -20]
comms: {full_rate_agents: )" + std::to_string(full_rate_agents) +
                                    R"(}
agents:
  - {id: 1, role: search, start_enu_m: [0, -20, 0]}
  - {id: 2, role: search, start_enu_m: [15, -20, 0]}
)",
                                "two.yaml");
}

TEST(BrainParams, DefaultsAreValid) {
  std::string error;
  EXPECT_TRUE(BrainParams{}.IsValid(&error)) << error;
}

TEST(BrainParams, AFieldOutOfRangeIsNamedWithItsValue) {
  BrainParams p;
  p.cruise_speed_m_s = -1.0;
  std::string error;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NE(error.find("cruise_speed_m_s"), std::string::npos) << error;
  EXPECT_NE(error.find("-1"), std::string::npos) << error;

  p = BrainParams{};
  p.election.timeout_min_s = 0.05;  // below the heartbeat
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_EQ(error.rfind("election", 0), 0u) << error;

  p = BrainParams{};
  p.orphan_persistence_s = p.coverage_period_s;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NE(error.find("orphan_persistence_s"), std::string::npos) << error;
}

TEST(BrainParams, ABrainRefusesInvalidParams) {
  BrainParams p;
  p.guidance.max_lead_m = 0.0;
  EXPECT_THROW(Brain(TwoAgents(25), 1, 1, p, 1), std::invalid_argument);
}

TEST(FittedBrainParams, ScalesTheProtocolsAndTheElectionOnce) {
  const BrainParams p;
  const BrainParams f = FittedBrainParams(p, 3.0, physics::ThesisAirframe());
  EXPECT_DOUBLE_EQ(f.coverage_period_s, 3.0 * p.coverage_period_s);
  EXPECT_DOUBLE_EQ(f.election.heartbeat_period_s, 3.0 * p.election.heartbeat_period_s);
  EXPECT_DOUBLE_EQ(f.election.timeout_min_s, 3.0 * p.election.timeout_min_s);
  EXPECT_DOUBLE_EQ(f.election.timeout_max_s, 3.0 * p.election.timeout_max_s);
  EXPECT_DOUBLE_EQ(f.deconfliction.climb_rate_m_s, p.climb_rate_m_s);
  EXPECT_GE(f.energy.floor_soc, p.energy.floor_soc);
  EXPECT_THROW(FittedBrainParams(p, 0.5, physics::ThesisAirframe()), std::invalid_argument);
}

// Drives agent 1 to leadership with agent 2's grants, then counts its heartbeats over
// `listen_s` protocol seconds. Returns the time of its first pre-vote in *first_prevote_s.
int HeartbeatsAsLeader(const mission::Scenario& sc, double listen_s, double* first_prevote_s) {
  Brain b(sc, 1, 1, BrainParams{}, 7);
  const VehicleView v;
  const double dt = 0.005;
  double t = 0.0, leader_since = -1.0;
  int beats = 0;
  *first_prevote_s = -1.0;
  while (t < 10.0 && (leader_since < 0.0 || t < leader_since + listen_s)) {
    t += dt;
    Outbox out;
    b.Tick(v, t, &out);
    for (const auto& m : out.election) {
      types::ElectionMessage reply;
      reply.sender_id = 2;
      reply.candidate_id = 1;
      reply.granted = true;
      reply.term = m.term;
      if (m.kind == types::ElectionKind::kPreVote) {
        if (*first_prevote_s < 0.0) *first_prevote_s = t;
        reply.kind = types::ElectionKind::kPreVoteReply;
      } else if (m.kind == types::ElectionKind::kRequestVote) {
        reply.kind = types::ElectionKind::kVote;
      } else if (m.kind == types::ElectionKind::kLeader) {
        if (leader_since < 0.0) leader_since = t;
        ++beats;
        reply.kind = types::ElectionKind::kVote;  // the follower's acknowledgement
      } else {
        continue;
      }
      Outbox ignored;
      b.OnElection(reply, t, &ignored);
    }
  }
  return beats;
}

TEST(Brain, AboveFullRateAgentsTheElectionHeartbeatAndTimeoutAreScaled) {
  const coordination::ElectionParams e;
  double full_rate_prevote = 0.0, scaled_prevote = 0.0;
  // Given the same two agents, at full rate and with a traffic scale of 2,
  const int full_rate = HeartbeatsAsLeader(TwoAgents(25), 2.0, &full_rate_prevote);
  const int scaled = HeartbeatsAsLeader(TwoAgents(1), 2.0, &scaled_prevote);
  // then the scaled leader says half as many heartbeats in the same time,
  EXPECT_NEAR(full_rate, 2.0 / e.heartbeat_period_s, 2.0);
  EXPECT_NEAR(scaled, 2.0 / (2.0 * e.heartbeat_period_s), 2.0);
  // and it waits a scaled election timeout before campaigning.
  EXPECT_GE(full_rate_prevote, e.timeout_min_s);
  EXPECT_LE(full_rate_prevote, e.timeout_max_s + 0.01);
  EXPECT_GE(scaled_prevote, 2.0 * e.timeout_min_s);
}

}  // namespace
}  // namespace swarm::brain
