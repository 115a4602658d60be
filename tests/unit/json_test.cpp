// The run log's forms: base64 bitsets round-trip and bad text is refused.
#include <random>

#include <gtest/gtest.h>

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

TEST(FromJsonTest, WhatTheRunLogHoldsComesBack) {
  types::AgentState s;
  s.agent_id = 3;
  s.incarnation = 9;
  s.seq = 41;
  s.mission_time_s = 12.5;
  s.role = types::Role::kRescue;
  s.mode = types::Mode::kReturnToBase;
  s.p_W = {1, 2, 3};
  s.battery_soc = 0.5;
  s.term = 4;
  s.leader_id = 2;
  s.scenario_digest = 0xfedcba9876543210ULL;  // above 2^53: whole only as a string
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

}  // namespace
}  // namespace swarm::app
