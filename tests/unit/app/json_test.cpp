// The run log's forms: base64 bitsets round-trip, every record a replay reads comes back
// equal, and bad text is refused.
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "support/fixtures.hpp"
#include "swarm/app/json.hpp"

namespace swarm::app {
namespace {

TEST(Base64Test, KnownVectorsAndRoundTrips) {
  const auto bytes = [](const std::string& s) {
    return std::vector<std::uint8_t>(s.begin(), s.end());
  };
  EXPECT_EQ(Base64(bytes("")), "");
  EXPECT_EQ(Base64(bytes("f")), "Zg==");
  EXPECT_EQ(Base64(bytes("fo")), "Zm8=");
  EXPECT_EQ(Base64(bytes("foo")), "Zm9v");
  EXPECT_EQ(Base64(bytes("foobar")), "Zm9vYmFy");
  std::mt19937 rng(1);
  for (int n = 0; n < 300; ++n) {
    std::vector<std::uint8_t> v(static_cast<size_t>(n));
    for (auto& b : v) b = static_cast<std::uint8_t>(rng());
    std::vector<std::uint8_t> back;
    ASSERT_TRUE(FromBase64(Base64(v), &back)) << n;
    EXPECT_EQ(back, v);
  }
}

TEST(Base64Test, RefusesWhatIsNotBase64) {
  std::vector<std::uint8_t> out = {7};
  for (const char* bad : {"Zg=", "Z===", "Zg=a", "Zm9v!A==", "=Zm9", "Zg==Zg=="}) {
    EXPECT_FALSE(FromBase64(bad, &out)) << bad;
  }
  EXPECT_EQ(out, std::vector<std::uint8_t>{7}) << "untouched on failure";
}

// A state with every field set, the digest above 2^53 (whole only as a string).
types::AgentState SampleState() {
  return testing::StateOf(3)
      .Incarnation(9)
      .Seq(41)
      .Time(12.5)
      .Role(types::Role::kRescue)
      .Mode(types::Mode::kReturnToBase)
      .At({1, 2, 3})
      .Velocity({-1, 0.5, 2})
      .Attitude(Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5))
      .Battery(0.25, 22.2)
      .Health(0.75)
      .Term(4)
      .Leader(2)
      .AllocationVersion(7)
      .UnackedReports(2)
      .Digest(0xfedcba9876543210ULL);
}

TEST(FromJsonTest, WhatTheRunLogHoldsComesBack) {
  const types::AgentState s = SampleState();
  types::AgentState back;
  ASSERT_TRUE(FromJson(ToJson(s), &back));
  EXPECT_EQ(back.scenario_digest, s.scenario_digest);
  EXPECT_EQ(back.agent_id, 3);
  EXPECT_EQ(back.mode, types::Mode::kReturnToBase);
  EXPECT_EQ(back.role, types::Role::kRescue);
  EXPECT_EQ(back.p_W, s.p_W);
  EXPECT_EQ(back.leader_id, 2);
  nlohmann::json broken = ToJson(s);
  broken["mode"] = "hovering";
  EXPECT_FALSE(FromJson(broken, &back));
  broken = ToJson(s);
  broken.erase("pos_enu_m");
  EXPECT_FALSE(FromJson(broken, &back));

  types::Detection d;
  d.detection_id = types::MakeDetectionId(2, 7, 1);
  d.reporter_id = 2;
  d.relay_id = 5;
  d.mission_time_s = 40.0;
  d.p_W = {10, 20, 0};
  types::Detection dback;
  ASSERT_TRUE(FromJson(ToJson(d), &dback));
  EXPECT_EQ(dback.detection_id, d.detection_id);
  EXPECT_EQ(dback.relay_id, 5);

  types::RescueTask r;
  r.task_id = 65537;
  r.rescuer_id = 6;
  r.status = types::RescueStatus::kDelivered;
  r.center_W = {100, 200};
  r.detection_ids = {d.detection_id};
  types::RescueTask rback;
  ASSERT_TRUE(FromJson(ToJson(r), &rback));
  EXPECT_EQ(rback.status, types::RescueStatus::kDelivered);
  EXPECT_EQ(rback.detection_ids, r.detection_ids);
  EXPECT_EQ(rback.center_W, r.center_W);

  const nlohmann::json c = {{"agent_id", 1}, {"seq", 2},  {"mission_time_s", 3.0},
                            {"cols", 4},     {"rows", 2}, {"swept_bits_b64", Base64({0xA5})}};
  types::CoverageState cback;
  ASSERT_TRUE(FromJson(c, &cback));
  EXPECT_EQ(cback.swept_bits, std::vector<std::uint8_t>{0xA5});
  nlohmann::json bad = c;
  bad["swept_bits_b64"] = "not base64!";
  EXPECT_FALSE(FromJson(bad, &cback));
}

// Every record type a replay reads: the log's form read back is the sample, field for field.
TEST(FromJsonTest, EveryRecordAReplayReadsComesBackEqual) {
  const types::AgentState s = SampleState();
  types::AgentState s2;
  ASSERT_TRUE(FromJson(ToJson(s), &s2));
  EXPECT_EQ(s2, s);

  types::CoverageState c;
  c.agent_id = 5;
  c.seq = 88;
  c.mission_time_s = 61.25;
  c.origin_W = {-50, 20};
  c.cell_size_m = 5.0;
  c.cols = 12;
  c.rows = 3;
  c.first_byte = 1;
  c.swept_bits = {0xA5, 0x0F, 0x80};
  types::CoverageState c2;
  ASSERT_TRUE(FromJson(ToJson(c), &c2));
  EXPECT_EQ(c2, c);
  EXPECT_EQ(ToJson(c)["swept_cell_count"], 9);

  types::Detection d;
  d.detection_id = types::MakeDetectionId(2, 7, 1);
  d.reporter_id = 2;
  d.relay_id = 5;
  d.mission_time_s = 40.0;
  d.p_W = {10, 20, 3};
  d.confidence = 0.875;
  d.looks = 4;
  types::Detection d2;
  ASSERT_TRUE(FromJson(ToJson(d), &d2));
  EXPECT_EQ(d2, d);

  types::RescueTask r;
  r.task_id = 65537;
  r.issuer_id = 1;
  r.rescuer_id = 6;
  r.term = 2;
  r.revision = 3;
  r.status = types::RescueStatus::kDelivered;
  r.mission_time_s = 300.5;
  r.center_W = {100, 200};
  r.radius_m = 35.0;
  r.flight_level_m = 120.0;
  r.detection_ids = {d.detection_id, 99};
  types::RescueTask r2;
  ASSERT_TRUE(FromJson(ToJson(r), &r2));
  EXPECT_EQ(r2, r);

  types::Event e;
  e.source_id = 4;
  e.seq = 12;
  e.mission_time_s = 8.5;
  e.severity = types::Severity::kAlarm;
  e.code = "candidate";
  e.text = "a sighting";
  e.p_W = {1, 2, 0};
  types::Event e2;
  ASSERT_TRUE(FromJson(ToJson(e), &e2));
  EXPECT_EQ(e2, e);
  types::Event nowhere = e;  // an event about no place: all NaN, null in the log
  nowhere.p_W.setConstant(std::numeric_limits<double>::quiet_NaN());
  ASSERT_TRUE(FromJson(ToJson(nowhere), &e2));
  EXPECT_EQ(e2, nowhere);

  types::CommandAck a;
  a.agent_id = 3;
  a.command_id = 0x1234567890ULL;
  a.accepted = false;
  a.reason = "the mission has not started";
  a.mission_time_s = 0.0;
  types::CommandAck a2;
  ASSERT_TRUE(FromJson(ToJson(a), &a2));
  EXPECT_EQ(a2, a);
}

}  // namespace
}  // namespace swarm::app
