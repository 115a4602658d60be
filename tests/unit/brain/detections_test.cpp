// The detection desk: candidates confirmed by repeated sightings, one report per survivor,
// deference to the owner of the survivor's cells, acknowledgements and republication.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "swarm/brain/detections.hpp"
#include "swarm/planning/geometry.hpp"

namespace swarm::brain {
namespace {

const planning::DetectionRates kRates{0.05, 0.1, false};
const planning::Polygon kView = planning::Rectangle({0, 0}, {100, 100});

planning::Observation Seen(double x, double y) { return {{x, y}, true, 0}; }

types::DetectionAck Ack(std::uint64_t id) {
  types::DetectionAck a;
  a.detection_id = id;
  return a;
}

DeskContext At(double t, bool leader = false, types::AgentId owner = types::kNoAgent) {
  DeskContext at;
  at.t = t;
  at.p = t;
  at.leader = leader;
  at.live_owner = [owner](const Eigen::Vector2d&) { return owner; };
  return at;
}

struct Desk {
  DetectionDesk desk{3, 1, DetectionParams{}, physics::Terrain{}};
  EventLog events{3};
  // One look at t seeing `seen`; returns what it said.
  Outbox Look(const std::vector<planning::Observation>& seen, const DeskContext& at) {
    Outbox out;
    desk.OnLook(kView, seen, kRates, at, &events, &out);
    return out;
  }
};

int EventsCoded(const Outbox& out, const std::string& code) {
  int n = 0;
  for (const auto& e : out.event) n += e.code == code ? 1 : 0;
  return n;
}

TEST(DetectionDesk, ASurvivorSeenThreeTimesIsReportedOnce) {
  Desk d;
  // Given a survivor sighted at about the same place look after look,
  EXPECT_TRUE(d.Look({Seen(50, 50)}, At(1)).detection.empty());
  const Outbox second = d.Look({Seen(51, 50)}, At(2));
  EXPECT_TRUE(second.detection.empty()) << "two sightings are a candidate, not a report";
  EXPECT_EQ(EventsCoded(second, "candidate"), 1);
  // then the third sighting makes one report, from this agent, at the sightings' mean,
  const Outbox third = d.Look({Seen(50, 51)}, At(3));
  ASSERT_EQ(third.detection.size(), 1u);
  EXPECT_EQ(third.detection[0].reporter_id, 3u);
  EXPECT_EQ(third.detection[0].relay_id, types::kNoAgent);
  EXPECT_NEAR(third.detection[0].p_W.x(), 50.33, 0.01);
  EXPECT_EQ(third.detection[0].looks, 3u);
  EXPECT_GT(third.detection[0].confidence, 0.95);
  EXPECT_EQ(EventsCoded(third, "detection"), 1);
  // and more sightings of it report nothing more.
  EXPECT_TRUE(d.Look({Seen(50, 50)}, At(4)).detection.empty());
  EXPECT_EQ(d.desk.detections().size(), 1u);
}

TEST(DetectionDesk, TwoSurvivorsInOneLookAreTwoReportsHoweverClose) {
  Desk d;
  Outbox out;
  for (int k = 1; k <= 3; ++k) out = d.Look({Seen(50, 50), Seen(51, 50)}, At(k));
  EXPECT_EQ(out.detection.size(), 2u);
}

TEST(DetectionDesk, ACandidateLookedAtAndNotSeenFadesAndIsForgotten) {
  Desk d;
  // Given a candidate sighted twice (P = 0.97),
  d.Look({Seen(50, 50)}, At(1));
  d.Look({Seen(50, 50)}, At(2));
  // when five looks that held it do not see it, it fades below 1e-3 and is forgotten,
  for (int k = 3; k <= 7; ++k) EXPECT_TRUE(d.Look({}, At(k)).detection.empty());
  // so three sightings later start afresh from the prior and make one report at the third
  // (the faded one, had it stayed, would not be above the confirmation threshold).
  EXPECT_TRUE(d.Look({Seen(50, 50)}, At(8)).detection.empty());
  EXPECT_TRUE(d.Look({Seen(50, 50)}, At(9)).detection.empty());
  EXPECT_EQ(d.Look({Seen(50, 50)}, At(10)).detection.size(), 1u);
}

TEST(DetectionDesk, ASurvivorInALiveOwnersCellsWaitsForItsOwner) {
  const DetectionParams params;
  Desk d;
  // Given a confirmed survivor in agent 5's cells, agent 5 alive,
  for (int k = 1; k <= 3; ++k) d.Look({Seen(50, 50)}, At(k, false, 5));
  Outbox out;
  d.desk.Confirm(At(3.0 + 0.5 * params.defer_to_owner_s, false, 5), &d.events, &out);
  EXPECT_TRUE(out.detection.empty()) << "the owner has its time to report";
  // when the owner says nothing for defer_to_owner_s, this agent reports it.
  d.desk.Confirm(At(3.0 + params.defer_to_owner_s, false, 5), &d.events, &out);
  EXPECT_EQ(out.detection.size(), 1u);
}

TEST(DetectionDesk, TheOwnersReportExplainsTheCandidate) {
  const DetectionParams params;
  Desk d;
  for (int k = 1; k <= 3; ++k) d.Look({Seen(50, 50)}, At(k, false, 5));
  types::Detection theirs;
  theirs.detection_id = types::MakeDetectionId(5, 1, 1);
  theirs.reporter_id = 5;
  theirs.relay_id = 9;
  theirs.p_W = Eigen::Vector3d(52, 50, 0);
  d.desk.OnDetection(theirs);
  EXPECT_EQ(d.desk.detections().at(theirs.detection_id).relay_id, types::kNoAgent);
  Outbox out;
  d.desk.Confirm(At(10.0 + params.defer_to_owner_s, false, 5), &d.events, &out);
  EXPECT_TRUE(out.detection.empty()) << "one report per survivor";
}

TEST(DetectionDesk, ReportsAreSaidAgainUntilAcknowledgedAndALeaderRelaysThemAll) {
  Desk d;
  for (int k = 1; k <= 3; ++k) d.Look({Seen(50, 50)}, At(k));
  types::Detection theirs;
  theirs.detection_id = types::MakeDetectionId(5, 1, 1);
  theirs.reporter_id = 5;
  theirs.p_W = Eigen::Vector3d(10, 10, 0);
  d.desk.OnDetection(theirs);
  const auto none_gone = [](types::AgentId) { return false; };
  const auto five_gone = [](types::AgentId id) { return id == 5; };
  EXPECT_EQ(d.desk.Unacked(false, none_gone), 1u);
  EXPECT_EQ(d.desk.Unacked(true, none_gone), 2u);
  Outbox out;
  d.desk.Republish(false, false, none_gone, &out);
  ASSERT_EQ(out.detection.size(), 1u) << "a follower says its own";
  out.Clear();
  // Its reporter gone, a follower answers for it too, relayed, until it is acknowledged.
  EXPECT_EQ(d.desk.Unacked(false, five_gone), 2u);
  d.desk.Republish(false, false, five_gone, &out);
  ASSERT_EQ(out.detection.size(), 2u);
  for (const auto& r : out.detection) {
    EXPECT_EQ(r.relay_id, r.reporter_id == 5 ? 3u : types::kNoAgent);
  }
  out.Clear();
  d.desk.Republish(false, true, none_gone, &out);
  ASSERT_EQ(out.detection.size(), 2u) << "a leader relays all it knows";
  for (const auto& r : out.detection) EXPECT_EQ(r.relay_id, 3u);
  // Acknowledged: said again only with the republish of everything.
  d.desk.OnAck(Ack(out.detection[0].detection_id));
  d.desk.OnAck(Ack(out.detection[1].detection_id));
  EXPECT_EQ(d.desk.Unacked(true, none_gone), 0u);
  out.Clear();
  d.desk.Republish(false, true, none_gone, &out);
  EXPECT_TRUE(out.detection.empty());
  d.desk.Republish(true, true, none_gone, &out);
  EXPECT_EQ(out.detection.size(), 2u);
  // A follower says a gone reporter's report again only until it is acknowledged.
  out.Clear();
  EXPECT_EQ(d.desk.Unacked(false, five_gone), 0u);
  d.desk.Republish(true, false, five_gone, &out);
  ASSERT_EQ(out.detection.size(), 1u) << "acknowledged, it is the ground station's";
  EXPECT_EQ(out.detection[0].reporter_id, 3u);
}

TEST(DetectionDesk, ParamsAreValidatedWhereAccepted) {
  DetectionParams p;
  p.confirm_posterior = p.prior;
  std::string error;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NE(error.find("confirm_posterior"), std::string::npos);
  EXPECT_THROW(DetectionDesk(1, 1, p, physics::Terrain{}), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::brain
