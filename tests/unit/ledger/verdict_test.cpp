// The mission's verdict: "complete" only when the area was swept, every true survivor named by
// a report and no agent lost without an injected fault; otherwise what went wrong, by reason.
#include "swarm/ledger/verdict.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

namespace swarm::ledger {
namespace {

mission::Scenario Small() { return testing::TestScenario("small_3.yaml"); }

void Swept(const mission::Scenario& sc, MissionTracker* tr, double fraction = 1.0) {
  planning::CoverageGrid g(sc.area_W, sc.coverage_cell_m);
  g.RecordLook(planning::Rectangle({-10, -10}, {-10 + 320 * fraction, 310}), 1.0);
  types::CoverageState c;
  c.agent_id = 1;
  c.cols = static_cast<std::uint32_t>(g.cols());
  c.rows = static_cast<std::uint32_t>(g.rows());
  c.swept_bits = g.bits();
  c.mission_time_s = 200.0;
  // Witnessed by a state over the area, so the claim is plausible.
  for (double x = 0; x <= 300; x += 20) {
    for (double y = 0; y <= 300; y += 20) {
      types::AgentState s;
      s.agent_id = 1;
      s.incarnation = 1;
      s.mission_time_s = 100.0;
      s.p_W = {x, y, 50};
      tr->OnState(s);
    }
  }
  tr->OnCoverage(c);
}

void Landed(const mission::Scenario& sc, MissionTracker* tr, types::AgentId failed = 0) {
  for (const auto& a : sc.agents) {
    types::AgentState s;
    s.agent_id = a.id;
    s.incarnation = 2;
    s.seq = 1;
    s.mission_time_s = 300.0;
    s.mode = a.id == failed ? types::Mode::kFailed : types::Mode::kLanded;
    tr->OnState(s);
  }
}

void Report(MissionTracker* tr, std::uint32_t n, double x, double y) {
  types::Detection d;
  d.detection_id = types::MakeDetectionId(1, 1, n);
  d.reporter_id = 1;
  d.p_W = {x, y, 0};
  d.mission_time_s = 100.0 + n;
  tr->OnDetection(d);
}

bool Has(const Verdict& v, const std::string& code) {
  for (const auto& r : v.reasons) {
    if (r.code == code) return true;
  }
  return false;
}

TEST(Verdict, CompleteWhenSweptReportedAndNobodyLost) {
  const auto sc = Small();
  MissionTracker tr(sc);
  Swept(sc, &tr);
  for (const auto& s : sc.survivors)
    Report(&tr, static_cast<std::uint32_t>(s.id), s.p_W.x(), s.p_W.y());
  Landed(sc, &tr);
  ASSERT_TRUE(tr.MissionComplete());
  const Verdict v = Judge(sc, tr, {true, 300.0, true});
  EXPECT_EQ(v.outcome, Outcome::kComplete);
  EXPECT_TRUE(v.reasons.empty());
  EXPECT_EQ(ExitCode(v.outcome), 0);
}

TEST(Verdict, ASurvivorNoReportNamesMakesItIncomplete) {
  // Two survivors 9 m apart and one report between them, nearer the first: the first is found,
  // the second is not, and the verdict says one report covers both.
  auto sc = Small();
  sc.survivors.push_back({4, {69, 240}});
  MissionTracker tr(sc);
  Swept(sc, &tr);
  Report(&tr, 1, 62, 240);
  Report(&tr, 2, 150, 150);
  Report(&tr, 3, 260, 40);
  Landed(sc, &tr);
  EXPECT_EQ(tr.TrueSurvivorsFound(), 3) << "a report names one survivor, not two";
  const Verdict v = Judge(sc, tr, {tr.MissionComplete(), 300.0, true});
  EXPECT_EQ(v.outcome, Outcome::kIncomplete);
  ASSERT_EQ(v.reasons.size(), 1u);
  EXPECT_EQ(v.reasons[0].code, "unreported_survivor");
  EXPECT_EQ(v.reasons[0].text,
            "survivor 4 at (69, 240) was never reported (the report there names survivor 1: one "
            "report covers both)");
  EXPECT_EQ(ExitCode(v.outcome), 3);
  // Without truth (a real incident), the reports are all there is.
  EXPECT_EQ(Judge(sc, tr, {true, 300.0, false}).outcome, Outcome::kComplete);
}

TEST(Verdict, AHealthyAgentThatFailedIsALossAnInjectedOneIsNot) {
  const auto sc = Small();
  MissionTracker tr(sc);
  Swept(sc, &tr);
  for (const auto& s : sc.survivors)
    Report(&tr, static_cast<std::uint32_t>(s.id), s.p_W.x(), s.p_W.y());
  Landed(sc, &tr, 2);
  Verdict v = Judge(sc, tr, {tr.MissionComplete(), 300.0, true});
  EXPECT_EQ(v.outcome, Outcome::kCompleteWithLosses);
  EXPECT_TRUE(Has(v, "agent_failed"));
  EXPECT_EQ(ExitCode(v.outcome), 4);
  // Agent 2 said it took an injected fault: its failure was the test's.
  types::Event accepted;
  accepted.source_id = 2;
  accepted.code = "fault_accepted";
  tr.OnEvent(accepted);
  EXPECT_EQ(Judge(sc, tr, {true, 300.0, true}).outcome, Outcome::kComplete);
  // A silent one without an injected fault is a loss too.
  tr.SetGone(3, true);
  v = Judge(sc, tr, {true, 300.0, true});
  EXPECT_EQ(v.outcome, Outcome::kCompleteWithLosses);
  EXPECT_TRUE(Has(v, "agent_lost"));
}

TEST(Verdict, AnAreaSweptShortOrAMissionThatNeverEndedIsIncomplete) {
  const auto sc = Small();
  MissionTracker tr(sc);
  Swept(sc, &tr, 0.5);
  Landed(sc, &tr);
  const Verdict v = Judge(sc, tr, {tr.MissionComplete(), 900.0, true});
  EXPECT_EQ(v.outcome, Outcome::kIncomplete);
  EXPECT_TRUE(Has(v, "timeout"));
  EXPECT_TRUE(Has(v, "coverage"));
  EXPECT_TRUE(Has(v, "unreported_survivor"));
  EXPECT_FALSE(Has(v, "agent_failed"));
}

}  // namespace
}  // namespace swarm::ledger
