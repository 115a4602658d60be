// IDL <-> core conversions: exact round trips through the CDR wire format, and rejection of
// every malformed field a hostile sample could carry.
#include "swarm/comms/convert.hpp"

#include <cmath>
#include <limits>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include "support/fixtures.hpp"
#include "swarm/comms/topics.hpp"

namespace swarm::comms {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

types::Region Square(double x, double y, double side) {
  return {{{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}}};
}

types::AgentState SampleState() {
  return testing::StateOf(7)
      .Incarnation(0xDEADBEEF)
      .Seq(123456)
      .Time(812.125)
      .Role(types::Role::kRescue)
      .Mode(types::Mode::kReturnToBase)
      .At({101.5, -3.25, 99.0})
      .Velocity({1.0, 2.0, -0.5})
      .Onward({10.0, 0.0, -3.0})
      .Attitude(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized())))
      .Battery(0.61, 11.4)
      .Health(0.9)
      .Term(4)
      .Leader(5)
      .AllocationVersion(9);
}

// Serialises the IDL form to CDR and back, as DDS does on the wire.
template <typename Topic>
typename Topic::Idl ThroughWire(const typename Topic::Idl& in) {
  typename Topic::PubSub type;
  typename Topic::Idl copy = in;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&copy)());
  EXPECT_TRUE(type.serialize(&copy, &payload));
  typename Topic::Idl out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

template <typename Topic>
typename Topic::Core RoundTrip(const typename Topic::Core& in) {
  typename Topic::Core out;
  std::string why;
  EXPECT_TRUE(FromIdl(ThroughWire<Topic>(ToIdl(in)), &out, &why)) << why;
  return out;
}

template <typename Topic>
std::string Rejection(const typename Topic::Idl& in) {
  typename Topic::Core out;
  std::string why;
  EXPECT_FALSE(FromIdl(in, &out, &why));
  return why;
}

TEST(ConvertTest, AgentStateRoundTrip) {
  const types::AgentState s = SampleState();
  EXPECT_EQ(RoundTrip<topics::State>(s), s);
}

TEST(ConvertTest, AgentStateUnknownBatteryIsAllowed) {
  types::AgentState s = SampleState();
  s.battery_soc = kNaN;
  s.battery_voltage_v = kNaN;
  const types::AgentState r = RoundTrip<topics::State>(s);
  EXPECT_TRUE(std::isnan(r.battery_soc));
  EXPECT_TRUE(std::isnan(r.battery_voltage_v));
}

TEST(ConvertTest, AgentStateRejections) {
  msg::AgentState m = ToIdl(SampleState());
  m.agent_id(0);
  EXPECT_EQ(Rejection<topics::State>(m), "agent_id is 0");
  m = ToIdl(SampleState());
  m.flight_mode(static_cast<msg::Mode>(77));
  EXPECT_EQ(Rejection<topics::State>(m), "flight_mode out of range");
  m = ToIdl(SampleState());
  m.agent_role(static_cast<msg::Role>(2));
  EXPECT_EQ(Rejection<topics::State>(m), "agent_role out of range");
  m = ToIdl(SampleState());
  m.pos_enu_m({0.0, kNaN, 0.0});
  EXPECT_EQ(Rejection<topics::State>(m), "pos_enu_m is not finite");
  m = ToIdl(SampleState());
  m.onward_vel_enu_m_s({kNaN, 0.0, 0.0});
  EXPECT_EQ(Rejection<topics::State>(m), "onward_vel_enu_m_s is not finite");
  m = ToIdl(SampleState());
  m.att_q_wb({2.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(Rejection<topics::State>(m), "att_q_wb is not a unit quaternion");
  m = ToIdl(SampleState());
  m.battery_soc(1.5);
  EXPECT_EQ(Rejection<topics::State>(m), "battery_soc outside [0, 1]");
  m = ToIdl(SampleState());
  m.health(-0.1);
  EXPECT_EQ(Rejection<topics::State>(m), "health outside [0, 1]");
  m = ToIdl(SampleState());
  m.mission_time_s(std::numeric_limits<double>::infinity());
  EXPECT_EQ(Rejection<topics::State>(m), "mission_time_s is not finite");
  m = ToIdl(SampleState());
  m.term(0xFFFFFFFFu);
  EXPECT_EQ(Rejection<topics::State>(m), "term 4294967295 at or above the bound 1073741824");
}

TEST(ConvertTest, TermsBelowTheBoundPassAndTheBoundItselfIsRejectedOnEveryTopicThatCarriesOne) {
  types::AgentState s = SampleState();
  s.term = types::kMaxTerm - 1;
  EXPECT_EQ(RoundTrip<topics::State>(s).term, types::kMaxTerm - 1);
  // The bound is never reachable: a term at it would leave no later term to elect.
  msg::AgentState at = ToIdl(SampleState());
  at.term(types::kMaxTerm);
  EXPECT_EQ(Rejection<topics::State>(at), "term 1073741824 at or above the bound 1073741824");
  msg::ElectionMessage e = ToIdl(types::ElectionMessage{3, types::ElectionKind::kLeader,
                                                        types::kMaxTerm + 1, 3, false, 0.5, 1.0});
  EXPECT_EQ(Rejection<topics::Election>(e), "term 1073741825 at or above the bound 1073741824");
  types::Allocation a;
  a.issuer_id = 5;
  msg::Allocation am = ToIdl(a);
  am.term(types::kMaxTerm + 7);
  EXPECT_EQ(Rejection<topics::AllocationTopic>(am),
            "term 1073741831 at or above the bound 1073741824");
  types::RescueTask r;
  r.issuer_id = 5;
  r.rescuer_id = 6;
  msg::RescueTask rm = ToIdl(r);
  rm.term(0x80000000u);
  EXPECT_EQ(Rejection<topics::Rescue>(rm), "term 2147483648 at or above the bound 1073741824");
}

TEST(ConvertTest, ElectionRoundTripAndRejections) {
  types::ElectionMessage e{3, types::ElectionKind::kVote, 12, 5, true, 0.75, 33.5};
  EXPECT_EQ(RoundTrip<topics::Election>(e), e);
  msg::ElectionMessage m = ToIdl(e);
  m.kind(static_cast<msg::ElectionKind>(5));
  EXPECT_EQ(Rejection<topics::Election>(m), "kind out of range");
  m = ToIdl(e);
  m.score(kNaN);
  EXPECT_EQ(Rejection<topics::Election>(m), "score outside [0, 1]");
  m = ToIdl(e);
  m.sender_id(0);
  EXPECT_EQ(Rejection<topics::Election>(m), "sender_id is 0");
}

TEST(ConvertTest, AllocationRoundTripAndRejections) {
  types::Allocation a;
  a.issuer_id = 5;
  a.term = 2;
  a.version = 17;
  a.mission_time_s = 60.0;
  a.assignments.push_back({1, types::SearchPattern::kParallelTrack, {Square(0, 0, 200)}});
  a.assignments.push_back(
      {2, types::SearchPattern::kContour, {Square(200, 0, 200), Square(400, 0, 100)}});
  EXPECT_EQ(RoundTrip<topics::AllocationTopic>(a), a);

  msg::Allocation m = ToIdl(a);
  m.assignments()[1].pattern(static_cast<msg::SearchPattern>(40));
  EXPECT_EQ(Rejection<topics::AllocationTopic>(m), "assignment pattern out of range");
  m = ToIdl(a);
  m.assignments()[0].regions()[0].vertices_enu_m().resize(2);
  EXPECT_EQ(Rejection<topics::AllocationTopic>(m), "region has fewer than 3 vertices");
  m = ToIdl(a);
  m.assignments()[0].regions()[0].vertices_enu_m()[1].x_m(kNaN);
  EXPECT_EQ(Rejection<topics::AllocationTopic>(m), "region vertex is not finite");
  m = ToIdl(a);
  m.assignments().resize(129);
  EXPECT_EQ(Rejection<topics::AllocationTopic>(m), "more than 128 assignments");
  m = ToIdl(a);
  m.assignments()[0].regions().resize(17, m.assignments()[0].regions()[0]);
  EXPECT_EQ(Rejection<topics::AllocationTopic>(m), "more than 16 regions");
}

TEST(ConvertTest, CoverageRoundTripAndRejections) {
  types::CoverageState c;
  c.agent_id = 4;
  c.seq = 3;
  c.mission_time_s = 10.0;
  c.origin_W = {0, 0};
  c.cell_size_m = 10.0;
  c.cols = 100;
  c.rows = 100;
  c.swept_bits.assign(1250, 0);
  c.swept_bits[0] = 0x81;
  c.swept_bits[1249] = 0xFF;
  EXPECT_EQ(RoundTrip<topics::Coverage>(c), c);

  types::CoverageState w = c;  // a window of the last 10 bytes
  w.first_byte = 1240;
  w.swept_bits.assign(10, 0x11);
  EXPECT_EQ(RoundTrip<topics::Coverage>(w), w);
  EXPECT_FALSE(w.IsSnapshot());
  EXPECT_TRUE(c.IsSnapshot());

  msg::CoverageState m = ToIdl(c);
  m.swept_bits().push_back(0);
  EXPECT_EQ(Rejection<topics::Coverage>(m), "swept_bits run past the bitset of cols * rows");
  m = ToIdl(w);
  m.first_byte(1241);
  EXPECT_EQ(Rejection<topics::Coverage>(m), "swept_bits run past the bitset of cols * rows");
  m.first_byte(0xFFFFFFFFu);  // no wrap-around
  EXPECT_EQ(Rejection<topics::Coverage>(m), "swept_bits run past the bitset of cols * rows");
  m = ToIdl(c);
  m.swept_bits().clear();
  EXPECT_EQ(Rejection<topics::Coverage>(m), "swept_bits is empty");
  m = ToIdl(c);
  m.cols(0);
  EXPECT_EQ(Rejection<topics::Coverage>(m), "grid size out of range");
  m = ToIdl(c);
  m.cols(200000);
  m.rows(200000);
  EXPECT_EQ(Rejection<topics::Coverage>(m), "grid size out of range");
  m = ToIdl(c);
  m.cell_size_m(0.0);
  EXPECT_EQ(Rejection<topics::Coverage>(m), "cell_size_m is not positive");
}

TEST(ConvertTest, DetectionIdEncodesReporterAndIncarnation) {
  const uint64_t id = types::MakeDetectionId(9, 0x12345678, 42);
  EXPECT_EQ(types::DetectionReporter(id), 9);
  EXPECT_EQ((id >> 32) & 0xFFFF, 0x5678u);
  EXPECT_EQ(id & 0xFFFFFFFFu, 42u);
  EXPECT_NE(types::MakeDetectionId(9, 1, 42), types::MakeDetectionId(9, 2, 42));
  EXPECT_NE(types::MakeDetectionId(8, 1, 42), types::MakeDetectionId(9, 1, 42));
}

TEST(ConvertTest, DetectionRoundTripAndRejections) {
  types::Detection d{types::MakeDetectionId(3, 77, 1), 3, 5, 400.5, {120, 180, 0}, 0.97, 2};
  EXPECT_EQ(RoundTrip<topics::DetectionTopic>(d), d);
  msg::Detection m = ToIdl(d);
  m.reporter_id(4);  // id says 3
  EXPECT_EQ(Rejection<topics::DetectionTopic>(m), "detection_id does not belong to reporter_id");
  m = ToIdl(d);
  m.confidence(1.01);
  EXPECT_EQ(Rejection<topics::DetectionTopic>(m), "confidence outside [0, 1]");
  m = ToIdl(d);
  m.looks(0);
  EXPECT_EQ(Rejection<topics::DetectionTopic>(m), "looks is 0");

  types::DetectionAck ack{d.detection_id, 0, 401.0};
  EXPECT_EQ(RoundTrip<topics::DetectionAckTopic>(ack), ack);
  msg::DetectionAck ma = ToIdl(ack);
  ma.detection_id(5);  // reporter 0
  EXPECT_EQ(Rejection<topics::DetectionAckTopic>(ma), "detection_id names no reporter");
}

TEST(ConvertTest, RescueRoundTripAndRejections) {
  types::RescueTask r;
  r.task_id = 2;
  r.issuer_id = 5;
  r.rescuer_id = 8;
  r.term = 3;
  r.revision = 6;
  r.status = types::RescueStatus::kArrived;
  r.mission_time_s = 900;
  r.center_W = {150, 200};
  r.radius_m = 100;
  r.flight_level_m = 120;
  r.detection_ids = {types::MakeDetectionId(1, 1, 1), types::MakeDetectionId(2, 1, 4)};
  EXPECT_EQ(RoundTrip<topics::Rescue>(r), r);
  msg::RescueTask m = ToIdl(r);
  m.status(static_cast<msg::RescueStatus>(5));
  EXPECT_EQ(Rejection<topics::Rescue>(m), "status out of range");
  m = ToIdl(r);
  m.detection_ids().resize(65);
  EXPECT_EQ(Rejection<topics::Rescue>(m), "more than 64 detection ids");
  m = ToIdl(r);
  m.radius_m(-1);
  EXPECT_EQ(Rejection<topics::Rescue>(m), "radius_m is negative or not finite");
}

TEST(ConvertTest, CommandRoundTripAndRejections) {
  types::MissionCommand start{0, 1, types::CommandKind::kStart, 1797000000000000000LL, 20.0, {}};
  EXPECT_EQ(RoundTrip<topics::Command>(start), start);
  types::MissionCommand retask{3, 2, types::CommandKind::kRetask, 0, 1.0, Square(0, 0, 50)};
  EXPECT_EQ(RoundTrip<topics::Command>(retask), retask);

  msg::MissionCommand m = ToIdl(start);
  m.epoch_unix_ns(0);
  EXPECT_EQ(Rejection<topics::Command>(m), "start command without an epoch");
  m = ToIdl(start);
  m.time_scale(0.0);
  EXPECT_EQ(Rejection<topics::Command>(m), "time_scale outside [0.01, 1000]");
  m.time_scale(0.005);  // what no process, file or command line accepts either
  EXPECT_EQ(Rejection<topics::Command>(m), "time_scale outside [0.01, 1000]");
  m.time_scale(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(Rejection<topics::Command>(m), "time_scale outside [0.01, 1000]");
  m = ToIdl(retask);
  m.retask_region().vertices_enu_m().clear();
  EXPECT_EQ(Rejection<topics::Command>(m), "retask command without a region");
  m = ToIdl(start);
  m.kind(static_cast<msg::CommandKind>(99));
  EXPECT_EQ(Rejection<topics::Command>(m), "kind out of range");

  types::CommandAck ack{3, 2, false, "not a searcher", 12.0};
  EXPECT_EQ(RoundTrip<topics::CommandAckTopic>(ack), ack);
}

TEST(ConvertTest, OwnLongTextIsCutBelowItsBoundAndStillAccepted) {
  types::CommandAck ack{3, 2, false, std::string(300, 'x'), 12.0};
  EXPECT_EQ(RoundTrip<topics::CommandAckTopic>(ack).reason.size(), 127u);
  types::Event e{0, 1, 5.0, types::Severity::kAlarm, std::string(40, 'c'), std::string(400, 't')};
  const types::Event r = RoundTrip<topics::EventTopic>(e);
  EXPECT_EQ(r.code.size(), 31u);
  EXPECT_EQ(r.text.size(), 255u);
}

TEST(ConvertTest, ForeignTextCutOnReceiptOrHoldingEscapesIsRefused) {
  // A foreign writer's over-long string arrives cut to its bound: the cut cannot go unnoticed.
  msg::Event me = ToIdl(types::Event{4, 9, 1.0, types::Severity::kInfo, "landed", "ok"});
  me.code(std::string(40, 'c'));
  EXPECT_EQ(Rejection<topics::EventTopic>(me),
            "code reaches its 32-character bound (a longer one is cut on receipt)");
  me.code("Landed!");
  EXPECT_EQ(Rejection<topics::EventTopic>(me), "code holds a character other than a-z, 0-9 and _");
  me.code("landed");
  me.text(std::string(300, 't'));
  EXPECT_EQ(Rejection<topics::EventTopic>(me),
            "text reaches its 256-character bound (a longer one is cut on receipt)");
  me.text("agent 4 \x1b[2Jlanded");
  EXPECT_EQ(Rejection<topics::EventTopic>(me), "text holds a control character");
  me.text(
      "agent 4 landed at 3 \xc2\xb0"
      "C");  // UTF-8 passes
  types::Event accepted;
  std::string why;
  EXPECT_TRUE(FromIdl(ThroughWire<topics::EventTopic>(me), &accepted, &why)) << why;

  msg::CommandAck ma = ToIdl(types::CommandAck{3, 2, false, "no", 1.0});
  ma.reason(std::string(200, 'r'));
  EXPECT_EQ(Rejection<topics::CommandAckTopic>(ma),
            "reason reaches its 128-character bound (a longer one is cut on receipt)");
  ma.reason("no\r\nagent 9: accepted");
  EXPECT_EQ(Rejection<topics::CommandAckTopic>(ma), "reason holds a control character");
}

TEST(ConvertTest, FaultAndEventRoundTripAndRejections) {
  types::FaultCommand f{2, 10, types::FaultKind::kMotor, 1, 0.0, 15.0, 3.0};
  EXPECT_EQ(RoundTrip<topics::Fault>(f), f);
  msg::FaultCommand m = ToIdl(f);
  m.index(8);
  EXPECT_EQ(Rejection<topics::Fault>(m), "motor index above 7");
  m = ToIdl(f);
  m.target_id(0);
  EXPECT_EQ(Rejection<topics::Fault>(m), "target_id is 0");
  m = ToIdl(f);
  m.magnitude(-1.0);
  EXPECT_EQ(Rejection<topics::Fault>(m), "magnitude is negative or not finite");

  types::Event e{4, 9, 100.0, types::Severity::kWarning, "battery_low", "agent 4 at 20 %"};
  EXPECT_EQ(RoundTrip<topics::EventTopic>(e), e);
  msg::Event me = ToIdl(e);
  me.event_severity(static_cast<msg::Severity>(3));
  EXPECT_EQ(Rejection<topics::EventTopic>(me), "event_severity out of range");
  me = ToIdl(e);
  me.code("");
  EXPECT_EQ(Rejection<topics::EventTopic>(me), "code is empty");
}

TEST(ConvertTest, CorruptPayloadDoesNotDeserialize) {
  // A truncated CDR payload must fail cleanly, never crash or allocate without bound.
  topics::Coverage::PubSub type;
  msg::CoverageState m =
      ToIdl(types::CoverageState{4, 1, 0.0, {0, 0}, 1.0, 8, 8, std::vector<uint8_t>(8, 0xFF)});
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  ASSERT_TRUE(type.serialize(&m, &payload));
  payload.length = payload.length / 2;
  msg::CoverageState out;
  EXPECT_FALSE(type.deserialize(&payload, &out));
}

}  // namespace
}  // namespace swarm::comms
