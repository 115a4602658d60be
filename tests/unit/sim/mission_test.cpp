// The deterministic mission simulation: whole scenarios flown by the agents' brains over the
// simulated network, with crashes and a lossy network; and the ground station's tracker.
#include <cmath>
#include <memory>
#include <set>

#include <gtest/gtest.h>

#include "support/fixtures.hpp"
#include "swarm/coordination/allocation.hpp"
#include "swarm/ledger/tracker.hpp"
#include "swarm/ledger/verdict.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/physics/airframe.hpp"
#include "swarm/sim/mission_sim.hpp"

namespace swarm::sim {
namespace {

mission::Scenario Load(const std::string& name) { return testing::TestScenario(name); }

// A scenario of tests/data flown to its end (or to its max_duration_s and 600 s more).
std::unique_ptr<MissionSim> FlyData(const std::string& name, std::uint64_t seed) {
  const auto sc = testing::TestScenario(name);
  auto sim = std::make_unique<MissionSim>(sc, MissionSimParams{}, seed);
  EXPECT_TRUE(sim->Run(sc.max_duration_s + 600.0)) << name << " did not end";
  return sim;
}

// The verdict says complete, and no agent crashed or failed.
void ExpectCompleteWithoutLoss(const MissionSim& sim) {
  const ledger::Verdict v =
      ledger::Judge(sim.scenario(), sim.tracker(), {true, sim.mission_time(), true});
  EXPECT_EQ(v.outcome, ledger::Outcome::kComplete) << (v.reasons.empty() ? "" : v.reasons[0].text);
  for (const auto& id : sim.ids()) {
    EXPECT_FALSE(sim.agent(id).View().crashed) << "agent " << id;
    EXPECT_NE(sim.agent(id).brain().mode(), types::Mode::kFailed) << "agent " << id;
  }
}

// What every completed mission must show. With a lossy network two searchers may both report a
// survivor (each before hearing the other): then it is two reports of one survivor.
void ExpectSound(const MissionSim& sim, bool lossy = false) {
  const auto& tr = sim.tracker();
  EXPECT_DOUBLE_EQ(tr.coverage(), 1.0);
  EXPECT_EQ(tr.TrueSurvivorsFound(), static_cast<int>(sim.scenario().survivors.size()));
  EXPECT_EQ(tr.FalseReports(), 0);
  EXPECT_EQ(tr.SurvivorsReported(), static_cast<int>(sim.scenario().survivors.size()));
  // One report per survivor: the swarm does not report a survivor twice.
  if (!lossy) {
    EXPECT_EQ(tr.detections().size(), sim.scenario().survivors.size());
  }
  for (const auto& [term, leaders] : sim.leaders_by_term()) {
    EXPECT_LE(leaders.size(), 1u) << "two leaders in term " << term;
  }
  for (const auto& id : sim.ids()) {
    if (!sim.Alive(id)) continue;
    const auto mode = sim.agent(id).brain().mode();
    EXPECT_TRUE(mode == types::Mode::kLanded || mode == types::Mode::kIdle)
        << "agent " << id << " ends " << types::ToString(mode);
  }
  EXPECT_GT(sim.min_separation_m(), 5.0);
  EXPECT_EQ(sim.partition_violations(), 0u);
}

TEST(MissionSim, ThreeSearchersCoverTheAreaAndReportEverySurvivorOnce) {
  MissionSim sim(Load("small_3.yaml"), {}, 1);
  ASSERT_TRUE(sim.Run(900.0));
  ExpectSound(sim);
  EXPECT_TRUE(sim.allocations().empty()) << "nobody failed: the first allocation stands";
  EXPECT_GT(sim.acks_sent(), 0u);
}

TEST(MissionSim, IsAFunctionOfItsSeed) {
  MissionSim a(Load("small_3.yaml"), {}, 9), b(Load("small_3.yaml"), {}, 9);
  ASSERT_TRUE(a.Run(900.0));
  ASSERT_TRUE(b.Run(900.0));
  EXPECT_EQ(a.mission_time(), b.mission_time());
  ASSERT_EQ(a.tracker().detections().size(), b.tracker().detections().size());
  auto ia = a.tracker().detections().begin(), ib = b.tracker().detections().begin();
  for (; ia != a.tracker().detections().end(); ++ia, ++ib) EXPECT_EQ(ia->second, ib->second);
}

TEST(MissionSim, AKilledSearchersAreaIsReallocatedAndStillCovered) {
  MissionSim sim(Load("small_3.yaml"), {}, 2);
  while (sim.mission_time() < 60.0) sim.Step();
  sim.Crash(2);
  ASSERT_TRUE(sim.Run(1500.0));
  ExpectSound(sim);
  ASSERT_FALSE(sim.allocations().empty());
  for (const auto& a : sim.allocations()) {
    for (const auto& as : a.assignments) EXPECT_NE(as.agent_id, 2);
  }
}

TEST(MissionSim, AKilledLeaderIsReplacedAndTheMissionCompletes) {
  MissionSim sim(Load("small_3.yaml"), {}, 3);
  types::AgentId leader = types::kNoAgent;
  while (sim.mission_time() < 60.0 || leader == types::kNoAgent) {
    sim.Step();
    leader = sim.agent(1).brain().election().leader();
    ASSERT_LT(sim.mission_time(), 300.0) << "no leader elected";
  }
  const std::uint32_t term = sim.agent(leader).brain().election().term();
  sim.Crash(leader);
  ASSERT_TRUE(sim.Run(1500.0));
  ExpectSound(sim);
  bool replaced = false;
  for (const auto& [t, who] : sim.leaders_by_term()) {
    replaced = replaced || (t > term && !who.empty() && !who.count(leader));
  }
  EXPECT_TRUE(replaced);
}

TEST(MissionSim, LossAndDuplicationChangeNothingThatMatters) {
  for (std::uint64_t seed = 20; seed < 23; ++seed) {
    MissionSimParams p;
    p.network.loss = 0.2;
    p.network.duplicate = 0.1;
    MissionSim sim(Load("small_3.yaml"), p, seed);
    ASSERT_TRUE(sim.Run(1500.0)) << "seed " << seed;
    ExpectSound(sim, true);
  }
}

TEST(MissionSim, CaseStudyCompletesOverALossyNetwork) {
  // Lost dispatches, statuses, coverage and allocations are said again until they land.
  for (std::uint64_t seed = 3; seed <= 4; ++seed) {
    MissionSimParams p;
    p.network.loss = 0.05;
    MissionSim sim(Load("case_study.yaml"), p, seed);
    ASSERT_TRUE(sim.Run(2400.0)) << "seed " << seed;
    ExpectSound(sim, true);
    EXPECT_EQ(sim.tracker().TrueSurvivorsRescued(), 10) << "seed " << seed;
  }
}

int Reassignments(const MissionSim& sim) {
  int n = 0;
  for (const auto& e : sim.events()) n += e.code == "rescue_reassigned" ? 1 : 0;
  return n;
}

TEST(MissionSim, AKilledRescuersTaskIsFlownByAnotherRescuer) {
  MissionSim sim(Load("case_study.yaml"), {}, 1);
  while (sim.agent(6).brain().mode() != types::Mode::kRescue) {
    sim.Step();
    ASSERT_LT(sim.mission_time(), 1800.0) << "rescuer 6 never sent";
  }
  const double until = sim.mission_time() + 30.0;  // on its way out
  while (sim.mission_time() < until) sim.Step();
  sim.Crash(6);
  ASSERT_TRUE(sim.Run(2400.0));
  ExpectSound(sim);
  EXPECT_EQ(sim.tracker().TrueSurvivorsRescued(), 10);
  EXPECT_EQ(Reassignments(sim), 1);
}

TEST(MissionSim, AtFivePercentLossLevelsStayApartAndLiveRescuersKeepTheirTasks) {
  // Seed 6 found both. With layers ranked per role, searcher 5's top layer (100 + 4 x 5 m) was
  // rescuer 6's first (120 m): going home, it crossed that rescuer 3.3 m apart. And three
  // states of rescuer 9 in a row missed the leader as it hovered over its survivors: the
  // transport's lease reported it lost, and its task went to another rescuer.
  MissionSimParams p;
  p.network.loss = 0.05;
  MissionSim sim(Load("case_study.yaml"), p, 6);
  ASSERT_TRUE(sim.Run(2400.0));
  ExpectSound(sim, true);  // separation above 5 m among them
  EXPECT_EQ(sim.tracker().TrueSurvivorsRescued(), 10);
  EXPECT_EQ(Reassignments(sim), 0);
}

TEST(MissionSim, WhenNoSearcherIsLeftTheRescueGoesAheadWithWhatWasFound) {
  // Four searchers killed early over a lossy network: the last one runs low on battery and
  // goes home with cells unswept. The rescue once waited for max_duration_s (1800 s), and the
  // mission never ended. (A campaign found it with one kill at 159.6 s; four kills at 120 s
  // leave the swarm short of the area whatever the lossy network's draws.)
  MissionSimParams p;
  p.network.loss = 0.09;
  p.network.duplicate = 0.05;
  MissionSim sim(Load("case_study.yaml"), p, 1);
  while (sim.mission_time() < 120.0) sim.Step();
  for (const int id : {1, 2, 3, 4}) sim.Crash(static_cast<types::AgentId>(id));
  ASSERT_TRUE(sim.Run(2100.0));
  const auto& tr = sim.tracker();
  EXPECT_LT(tr.coverage(), 1.0);
  EXPECT_FALSE(tr.search_complete_s());
  ASSERT_TRUE(tr.search_ended_s());
  // Every one found is served.
  EXPECT_GE(tr.TrueSurvivorsFound(), 5);
  EXPECT_EQ(tr.TrueSurvivorsRescued(), tr.TrueSurvivorsFound());
  for (const auto& [id, task] : tr.tasks()) {
    EXPECT_LT(task.mission_time_s, 1800.0) << "task " << id << " still open at max_duration_s";
  }
  double first_exhausted = 1e9;
  int exhausted = 0;
  for (const auto& e : sim.events()) {
    if (e.code == "search_exhausted") {
      ++exhausted;
      first_exhausted = std::min(first_exhausted, e.mission_time_s);
    }
    EXPECT_NE(e.code, "search_timeout");
  }
  EXPECT_GT(exhausted, 0);
  EXPECT_LT(first_exhausted, *tr.search_ended_s()) << "the swarm knew before the last landed";
  for (const auto& [term, leaders] : sim.leaders_by_term()) EXPECT_LE(leaders.size(), 1u);
  // And the verdict does not call it complete: the area was not swept. The killed are no loss
  // of the mission's own making (the test killed them).
  const ledger::Verdict v = ledger::Judge(sim.scenario(), tr, {true, sim.mission_time(), true});
  EXPECT_EQ(v.outcome, ledger::Outcome::kIncomplete);
  ASSERT_FALSE(v.reasons.empty());
  EXPECT_EQ(v.reasons[0].code, "coverage");
  for (const auto& r : v.reasons) {
    EXPECT_TRUE(r.code == "coverage" || r.code == "unreported_survivor") << r.text;
  }
  EXPECT_EQ(static_cast<int>(v.reasons.size()), 1 + 10 - tr.TrueSurvivorsFound());
  EXPECT_GT(sim.min_separation_m(), 5.0);
}

TEST(MissionSim, AtFivePercentLossNoLiveSearcherLosesItsCells) {
  // The transport's lease (0.3 s, three states) runs out on live searchers over a lossy link:
  // the leader re-allocated seven times on seed 9, the searchers it took cells from loitered,
  // and the swarm came home on its batteries 3.5 % short of the area.
  MissionSimParams p;
  p.network.loss = 0.05;
  MissionSim sim(Load("case_study.yaml"), p, 9);
  ASSERT_TRUE(sim.Run(2400.0));
  int lost = 0, reallocations = 0;
  for (const auto& e : sim.events()) {
    lost += e.code == "member_lost";
    reallocations += e.code == "reallocation";
  }
  EXPECT_GT(lost, 10) << "the lossy link no longer makes the lease run out: a weaker test";
  EXPECT_EQ(reallocations, 0);
  ExpectSound(sim, true);
}

TEST(MissionSim, CrossingAgentsGiveWayUpwards) {
  // Two rescuers crossed on adjacent layers 5.03 m apart, the layer spacing less their
  // tracking error. The higher-ranked one now gives way: it climbs clear, or its climb or
  // descent waits for the other to pass. Which seed has a crossing moves
  // with every change of timing (seed 9 once, then 1, then 3): the seeds are flown in turn up
  // to the first that has one, and every one flown keeps its distance.
  int gave_way = 0, seed = 0;
  while (gave_way == 0 && seed < 16) {
    MissionSimParams p;
    p.network.loss = 0.05;
    MissionSim sim(Load("case_study.yaml"), p, ++seed);
    ASSERT_TRUE(sim.Run(2400.0)) << "seed " << seed;
    ExpectSound(sim, true);
    EXPECT_GT(sim.min_separation_m(), 8.0) << "seed " << seed;
    for (const auto& e : sim.events()) gave_way += e.code == "give_way" ? 1 : 0;
  }
  EXPECT_GT(gave_way, 0) << "no crossing in seeds 1-16: the test no longer tests giving way";
}

TEST(MissionSim, RescuersCanGoAsSurvivorsAreReported) {
  auto sc = Load("case_study.yaml");
  sc.rescue_as_found = true;
  MissionSim sim(sc, {}, 2);
  double first_dispatch = -1.0;
  while (sim.mission_time() < 2400.0 && !sim.tracker().MissionComplete()) {
    sim.Step();
    if (first_dispatch < 0.0 && !sim.tracker().tasks().empty()) first_dispatch = sim.mission_time();
  }
  ASSERT_TRUE(sim.tracker().MissionComplete());
  ExpectSound(sim);
  EXPECT_EQ(sim.tracker().TrueSurvivorsRescued(), 10);
  ASSERT_TRUE(sim.tracker().search_complete_s());
  EXPECT_LT(first_dispatch, *sim.tracker().search_complete_s());
}

TEST(MissionSim, CaseStudyFindsAndRescuesEverySurvivor) {
  MissionSim sim(Load("case_study.yaml"), {}, 1);
  // Hybrid: each searcher holds the Voronoi cell of its meeting point.
  while (sim.mission_time() < 10.0) sim.Step();
  const types::Allocation first = sim.agent(1).brain().allocation();
  EXPECT_TRUE(first.version == 0 && first.assignments.size() == 5);
  for (const auto& a : first.assignments) {
    EXPECT_EQ(a.pattern, types::SearchPattern::kExpandingSquare);
    ASSERT_EQ(a.regions.size(), 1u);
    EXPECT_TRUE(planning::Contains(a.regions[0].vertices_W,
                                   sim.scenario().meeting_points_W[a.agent_id - 1u]));
  }
  ASSERT_TRUE(sim.Run(1800.0));
  ExpectSound(sim);
  EXPECT_EQ(sim.tracker().TrueSurvivorsRescued(), 10);
  // The thesis' leader is a searcher, and so is ours.
  const auto leader = sim.tracker().leader();
  ASSERT_NE(sim.scenario().FindAgent(leader), nullptr);
  EXPECT_EQ(sim.scenario().FindAgent(leader)->role, types::Role::kSearch);
}

TEST(MissionSim, SquadronSearchSweepsInFormationBothWays) {
  for (const char* name :
       {"ch6/squadron_decentralised_5.yaml", "ch6/squadron_centralised_5.yaml"}) {
    MissionSim sim(Load(name), {}, 4);
    // Once sweeping, the line abreast keeps its spacing: neighbours one track spacing apart.
    double worst = 0.0;
    while (sim.mission_time() < 1500.0 && !sim.tracker().MissionComplete()) {
      sim.Step();
      const auto& b = sim.agent(1).brain();
      const double t = sim.mission_time();
      if (t < b.formation_start_s() + 5.0 || t > b.formation_start_s() + 150.0) continue;
      for (types::AgentId i = 1; i <= 5; ++i) {
        for (types::AgentId j = 1; j <= 5; ++j) {
          const double want =
              std::abs(sim.agent(i).brain().slot_offset_m() - sim.agent(j).brain().slot_offset_m());
          const Eigen::Vector3d d = sim.agent(i).vehicle().quadrotor().state().body.p_W -
                                    sim.agent(j).vehicle().quadrotor().state().body.p_W;
          worst = std::max(worst, std::abs(d.head<2>().norm() - want));
        }
      }
    }
    ASSERT_TRUE(sim.tracker().MissionComplete()) << name;
    ExpectSound(sim);
    EXPECT_LT(worst, 10.0) << name << ": formation error in metres";
    // Decentralised, nobody issues anything; centralised, the leader issues the plan once.
    const bool centralised = std::string(name).find("/squadron_centralised") != std::string::npos;
    EXPECT_EQ(sim.allocations().size(), centralised ? 1u : 0u) << name;
  }
}

TEST(MissionSim, SquadronSearchersLandAtTheirBasesWhenTheFormationEndsTheSearch) {
  // One and two searchers over a 400 m square: the formation's last pass completes the search,
  // and each goes home. (The formation step once wiped the homeward path it had just set, and
  // the searcher landed where the formation ended, 350 m from its base.)
  for (const char* strategy : {"squadron_decentralised", "squadron_centralised"}) {
    for (int n : {1, 2}) {
      std::string yaml = std::string("name: sq\nseed: 3\ntime_scale: 50\nstrategy: ") + strategy +
                         "\narea: {x_min_m: 0, y_min_m: 0, x_max_m: 400, y_max_m: 400}\n"
                         "base_enu_m: [200, 0]\nsearch_height_m: 100\ncoverage_cell_m: 10\n"
                         "max_duration_s: 1200\nagents:\n";
      for (int i = 0; i < n; ++i) {
        yaml += "  - {id: " + std::to_string(i + 1) + ", role: search, start_enu_m: [" +
                std::to_string(190 + 20 * i) + ", 10, 0]}\n";
      }
      MissionSim sim(mission::ParseScenario(yaml, "inline"), {}, 1);
      ASSERT_TRUE(sim.Run(1500.0)) << strategy << " " << n;
      for (const auto& a : sim.scenario().agents) {
        const auto& p = sim.agent(a.id).vehicle().quadrotor().state().body.p_W;
        EXPECT_LT((p.head<2>() - a.start_W.head<2>()).norm(), 5.0)
            << strategy << ", " << n << " searchers: agent " << a.id << " landed at "
            << p.transpose();
      }
    }
  }
}

TEST(MissionSim, SurvivorsAtTheCornersOfAnLShapedAreaAreAllReported) {
  // A survivor on each vertex of an L: a cell counted as swept when a footprint held its
  // centre, and the convex corners (1000, 500) and (0, 1000) were never under any footprint.
  std::string yaml =
      "name: corners\nseed: 1\ntime_scale: 50\nstrategy: distributed\n"
      "area: {polygon_enu_m: [[0,0],[1000,0],[1000,500],[500,500],[500,1000],[0,1000]]}\n"
      "base_enu_m: [250, 0]\nsearch_height_m: 100\ncoverage_cell_m: 10\n"
      "max_duration_s: 3000\nsurvivors:\n";
  const int corners[6][2] = {{0, 0}, {1000, 0}, {1000, 500}, {500, 500}, {500, 1000}, {0, 1000}};
  for (int k = 0; k < 6; ++k) {
    yaml += "  - {id: " + std::to_string(k + 1) + ", position_enu_m: [" +
            std::to_string(corners[k][0]) + ", " + std::to_string(corners[k][1]) + "]}\n";
  }
  yaml += "agents:\n";
  for (int i = 0; i < 5; ++i) {
    yaml += "  - {id: " + std::to_string(i + 1) + ", role: search, start_enu_m: [" +
            std::to_string(100 + 25 * i) + ", 20, 0]}\n";
  }
  MissionSim sim(mission::ParseScenario(yaml, "inline"), {}, 1);
  ASSERT_TRUE(sim.Run(3000.0));
  ExpectSound(sim);
  const ledger::Verdict v =
      ledger::Judge(sim.scenario(), sim.tracker(), {true, sim.mission_time(), true});
  EXPECT_EQ(v.outcome, ledger::Outcome::kComplete) << (v.reasons.empty() ? "" : v.reasons[0].text);
}

TEST(MissionSim, SurvivorsAMetreToTwelveMetresApartAreEachReported) {
  // Pairs 10, 1, 10 and 12 m apart: sightings within the association distance merged into one
  // candidate, and a report there stood for both (4 reports, "8 of 8 found").
  std::string yaml =
      "name: close\nseed: 1\ntime_scale: 50\nstrategy: distributed\n"
      "area: {x_min_m: 0, y_min_m: 0, x_max_m: 600, y_max_m: 600}\nbase_enu_m: [300, 0]\n"
      "search_height_m: 100\ncoverage_cell_m: 10\nmax_duration_s: 3000\nsurvivors:\n";
  const int pts[8][2] = {{100, 100}, {110, 100}, {300, 300}, {301, 300},
                         {500, 450}, {508, 456}, {200, 500}, {212, 500}};
  for (int k = 0; k < 8; ++k) {
    yaml += "  - {id: " + std::to_string(k + 1) + ", position_enu_m: [" +
            std::to_string(pts[k][0]) + ", " + std::to_string(pts[k][1]) + "]}\n";
  }
  yaml +=
      "agents:\n  - {id: 1, role: search, start_enu_m: [280, 10, 0]}\n"
      "  - {id: 2, role: search, start_enu_m: [300, 10, 0]}\n"
      "  - {id: 3, role: search, start_enu_m: [320, 10, 0]}\n"
      "  - {id: 4, role: rescue, start_enu_m: [360, 10, 0]}\n";
  MissionSim sim(mission::ParseScenario(yaml, "inline"), {}, 1);
  ASSERT_TRUE(sim.Run(3000.0));
  ExpectSound(sim);
  EXPECT_EQ(sim.tracker().TrueSurvivorsRescued(), 8);
  const ledger::Verdict v =
      ledger::Judge(sim.scenario(), sim.tracker(), {true, sim.mission_time(), true});
  EXPECT_EQ(v.outcome, ledger::Outcome::kComplete) << (v.reasons.empty() ? "" : v.reasons[0].text);
}

TEST(MissionSim, InWindNoHealthyAgentRunsItsBatteryFlat) {
  // tests/data/windy_rescue.yaml (a fuzzed scenario): going home at a fixed 25 %, a rescuer ran
  // flat against the wind 750 m from its base. Going home on the energy it takes, nobody fails.
  ExpectCompleteWithoutLoss(*FlyData("windy_rescue.yaml", 14));
}

TEST(MissionSim, AnAgentLandingDoesNotClimbBackIntoTheLevelOfOneCrossingOverIt) {
  // tests/data/crossing_home.yaml: 1.94 m between two searchers over their bases.
  const auto sim = FlyData("crossing_home.yaml", 74);
  ExpectCompleteWithoutLoss(*sim);
  EXPECT_GE(sim->min_separation_m(), 5.0);
}

// Flies tests/data/`file` with `seed`: no two agents within 5 m, and the whole area swept.
void ExpectApartAndSwept(const std::string& file, std::uint64_t seed) {
  const auto sc = testing::TestScenario(file);
  MissionSim sim(sc, {}, seed);
  ASSERT_TRUE(sim.Run(sc.max_duration_s + 600.0));
  EXPECT_GE(sim.min_separation_m(), 5.0);
  EXPECT_DOUBLE_EQ(sim.tracker().coverage(), 1.0);
}

TEST(MissionSim, ARowOfBasesDepartsALayerApart) { ExpectApartAndSwept("row_departure.yaml", 20); }

TEST(MissionSim, AgentsComingHomeFromAboveTheirLevelComeDownBeforeTheyCross) {
  ExpectApartAndSwept("home_from_above.yaml", 32);
}

TEST(MissionSim, ALandingAgentHoldsItsClimbOverAPeerCrossingItsBase) {
  ExpectApartAndSwept("landing_under_crossing.yaml", 183);
}

TEST(MissionSim, ASearcherOnAFreshPackFliesBackOutToFinishTheSearch) {
  // tests/data/two_packs.yaml: one pack does not sweep the area against the wind.
  mission::Scenario one_pack = Load("two_packs.yaml");
  one_pack.battery_swap_s = 0.0;
  MissionSim short_of_it(one_pack, {}, 317);
  ASSERT_TRUE(short_of_it.Run(one_pack.max_duration_s + 600.0));
  EXPECT_LT(short_of_it.tracker().coverage(), 1.0);
  EXPECT_TRUE(short_of_it.tracker().search_ended_s());
  EXPECT_EQ(short_of_it.agent(1).vehicle().packs_swapped(), 0);

  const auto sim = FlyData("two_packs.yaml", 317);
  ExpectCompleteWithoutLoss(*sim);
  EXPECT_DOUBLE_EQ(sim->tracker().coverage(), 1.0);
  EXPECT_EQ(sim->tracker().TrueSurvivorsFound(), 2);
  EXPECT_EQ(sim->agent(1).vehicle().packs_swapped(), 1);
  int fresh = 0, low = 0;
  for (const auto& e : sim->events()) {
    fresh += e.code == "fresh_pack";
    low += e.code == "low_battery";
    EXPECT_NE(e.code, "search_exhausted") << "a searcher alive comes back on a fresh pack";
  }
  EXPECT_EQ(low, 1);
  EXPECT_EQ(fresh, 1);
  EXPECT_EQ(sim->agent(1).brain().mode(), types::Mode::kLanded) << "down for good at the end";
}

TEST(MissionSim, SquadronsFromARowAcrossTheLegsTakeTheirSharesOfTheWholeRow) {
  ExpectApartAndSwept("squadron_row_across.yaml", 644);
}

TEST(MissionSim, AClimbToGiveWayStaysUnderOneComingDownOntoItsBase) {
  ExpectApartAndSwept("rescuer_over_a_row.yaml", 269);
}

TEST(MissionSim, ADescentIsHeldAboveAHoveringPeerItsClimbCanNoLongerTop) {
  ExpectApartAndSwept("descent_beside_hover.yaml", 519);
}

TEST(MissionSim, OneSettingOffAcrossARowWaitsForTheClimbsUnderItsWay) {
  ExpectApartAndSwept("set_off_over_a_climb.yaml", 812);
}

TEST(MissionSim, AGiveWayClimbStaysUnderAHoverAboutToSetOff) {
  ExpectApartAndSwept("climb_under_a_set_off.yaml", 788);
}

TEST(MissionSim, ADescentWaitsForAHoverBelowThatSaysItSetsOffAcrossIt) {
  ExpectApartAndSwept("descent_onto_a_set_off.yaml", 404);
}

TEST(MissionSim, AClimbWaitsOnlyWhereWaitingIsClearOfTheLevelsBelow) {
  ExpectApartAndSwept("wait_between_two_levels.yaml", 415);
}

TEST(MissionSim, AFormationIntoAHeadwindKeepsToThePaceItsMembersMake) {
  ExpectApartAndSwept("formation_into_the_wind.yaml", 827);
}

TEST(MissionSim, AStateGoesOutEarlyWhenTheWayOnChangesAndTheBeatHolds) {
  // small_3.yaml at time scale 50: states 0.1 protocol s (5 mission s) apart on the beat.
  const auto sc = Load("small_3.yaml");
  MissionSim sim(sc, {}, 3);
  const double period = RunnerParams{}.state_period_s;
  std::uint32_t seq = 0;
  double first = -1.0, said_at = -1.0, changed_at = -1.0;
  Eigen::Vector3d said = Eigen::Vector3d::Zero();
  types::Mode said_mode = types::Mode::kIdle;
  int early = 0, on_beat = 0;
  while (sim.mission_time() < 300.0) {
    sim.Step();
    const double p = sim.protocol_time();
    const auto& a = sim.agent(1);
    if (a.state_seq() != seq) {
      if (first < 0.0) first = p;
      const double phase = std::fmod(p - first + 1e-9, period);
      if (phase < 0.01 || phase > period - 0.01) {
        ++on_beat;
      } else {
        ++early;
        EXPECT_GE(p - said_at, 0.25 * period - 1e-6) << "no sooner than a quarter period";
      }
      seq = a.state_seq();
      said_at = p;
      said = a.brain().onward_W();
      said_mode = a.brain().mode();
      changed_at = -1.0;
    }
    const bool changed =
        (a.brain().onward_W() - said).norm() > 1.0 || a.brain().mode() != said_mode;
    if (changed && changed_at < 0.0) changed_at = p;
    if (changed_at >= 0.0) {
      ASSERT_LE(p - std::max(changed_at, said_at + 0.25 * period), 0.01)
          << "a change of the way on goes unsaid at mission time " << sim.mission_time();
    }
  }
  EXPECT_GT(early, 3) << "take-off, legs and the mode changes say themselves early";
  EXPECT_GE(on_beat, static_cast<int>((sim.protocol_time() - first) / period)) << "the beat";
}

TEST(MissionSim, AGiveWayClimbHoldsWhileTheVehicleIsStillOverTheOther) {
  ExpectApartAndSwept("climb_under_a_lagging_give_way.yaml", 978);
}

TEST(MissionSim, ASweepsEndAndClimbInPlaceAreSaidToAHoverBesideIt) {
  ExpectApartAndSwept("sweep_end_beside_a_hover.yaml", 2119);
}

TEST(MissionSim, OneSettingOffOnADescentWaitsForAFasterDescentOntoItsLevel) {
  ExpectApartAndSwept("set_off_under_a_descent.yaml", 2004);
}

TEST(MissionSim, AGiveWayWithNoRoomToClimbWaitsShortOfTheDescentItCrosses) {
  ExpectApartAndSwept("crossing_under_a_descent.yaml", 2273);
}

TEST(MissionSim, AClimbInARowDepartureStaysUnderOneOvertakingItFromBehind) {
  // The pass was at 31 s of a 868 s mission: the departure is flown, not the whole search.
  const auto sc = testing::TestScenario("overtaken_in_a_row_departure.yaml");
  MissionSim sim(sc, {}, 3198);
  while (sim.mission_time() < 60.0) sim.Step();
  EXPECT_GE(sim.min_separation_m(), 5.0);
  for (const auto& id : sim.ids()) EXPECT_FALSE(sim.agent(id).View().landed) << "agent " << id;
}

TEST(MissionSim, ARescuerAtACollectionOnABaseStandsAsideForItsSearcherToLand) {
  ExpectApartAndSwept("collection_on_a_base.yaml", 3004);
}

TEST(MissionSim, IdleSearchersTakeSharesOfTheOneStillSweepingALongCell) {
  const auto sim = FlyData("one_long_voronoi_cell.yaml", 3965);
  ExpectCompleteWithoutLoss(*sim);
  EXPECT_DOUBLE_EQ(sim->tracker().coverage(), 1.0);
  EXPECT_EQ(sim->tracker().TrueSurvivorsFound(), 1);
  int shared = 0;
  for (const auto& e : sim->events()) shared += e.code == "work_shared";
  EXPECT_GT(shared, 0);
}

// Every agent down on its own base, unhurt, with the landing charge of its airframe left.
void ExpectHomeWithTheLandingCharge(const MissionSim& sim, const std::string& airframe_name) {
  physics::Airframe airframe;
  ASSERT_TRUE(physics::AirframeByName(airframe_name, &airframe));
  const double floor = physics::SocFloorForThrust(airframe, 1.5);
  for (const auto& id : sim.ids()) {
    const auto v = sim.agent(id).View();
    EXPECT_FALSE(v.crashed) << "agent " << id;
    EXPECT_EQ(sim.agent(id).brain().mode(), types::Mode::kLanded) << "agent " << id;
    EXPECT_GE(v.battery_soc, floor - 0.02) << "agent " << id;
    EXPECT_LT((v.p_W - sim.scenario().FindAgent(id)->start_W).head<2>().norm(), 2.0)
        << "agent " << id;
  }
}

TEST(MissionSim, SearchersComingHomeOnWhatIsLeftLandSafely) {
  // tests/data/spent_landing.yaml: four of fourteen crashed on touchdown at their base.
  ExpectHomeWithTheLandingCharge(*FlyData("spent_landing.yaml", 19), "thesis");
}

TEST(MissionSim, TheSearchBoundOfALongStripIsTheWayToItsFarEnd) {
  // tests/data/long_strip.yaml: A / (N W v) is 243 s, but the far end is 3 km from the base.
  const auto sc = testing::TestScenario("long_strip.yaml");
  const brain::BrainParams params;
  const double w = params.camera.SweepWidth(sc.search_height_m);
  const double climb = sc.search_height_m / params.climb_rate_m_s;
  const double far = std::hypot(2990.0, 120.0);  // from (10, 180) to (3000, 300)
  EXPECT_NEAR(brain::FarthestFromStarts(sc, {{10, 120}, {10, 140}, {10, 160}, {10, 180}}), far,
              1e-6);
  const double bound = brain::SearchLowerBoundS(sc);
  EXPECT_NEAR(bound, (far - 0.5 * std::sqrt(2.0) * w) / params.cruise_speed_m_s + climb, 1e-6);
  EXPECT_GT(bound, sc.AreaSize() / (4 * w * params.cruise_speed_m_s) + climb + 40.0);
  MissionSim sim(sc, {}, 1);
  ASSERT_TRUE(sim.Run(sc.max_duration_s + 600.0));
  ASSERT_TRUE(sim.tracker().search_complete_s().has_value());
  const double ratio = *sim.tracker().search_complete_s() / bound;
  EXPECT_GT(ratio, 1.0);  // a bound
  // 328.8 s, 1.06 x, a strip 3 km long each (cut in blocks one after another: 482.8 s, 1.56 x).
  EXPECT_LT(ratio, 1.10);
}

TEST(MissionSim, SearchersFlyingHomeIntoAStrongGustyWindGetThere) {
  // tests/data/headwind_home.yaml: two of fourteen ran flat over their base, 2 km upwind.
  ExpectHomeWithTheLandingCharge(*FlyData("headwind_home.yaml", 17), "sar_1_5kg");
}

TEST(MissionSim, ASquadronMemberCatchingUpWithItsSlotClearsThePeakOnTheWay) {
  // tests/data/formation_peak.yaml: a late member flew into the side of a 147 m peak.
  ExpectCompleteWithoutLoss(*FlyData("formation_peak.yaml", 38));
}

TEST(MissionSim, ASquadronMemberLateAtItsStartJoinsItsSlotAtBoundedRates) {
  // tests/data/late_member.yaml: the late member dove into the ground chasing its slot.
  const auto sim = FlyData("late_member.yaml", 44);
  ExpectCompleteWithoutLoss(*sim);
  for (const auto& id : sim->ids()) {
    EXPECT_EQ(sim->agent(id).brain().mode(), types::Mode::kLanded) << "agent " << id;
  }
}

TEST(MissionSim, WhenNoRescuerCanFlyAnyMoreTheMissionEndsAndSaysWhatWasLeft) {
  // tests/data/spent_rescuer.yaml: its one rescuer serves four or five and lands spent. The
  // mission ran to max_duration_s; now the leader says rescue_exhausted and it ends.
  const auto sc = testing::TestScenario("spent_rescuer.yaml");
  MissionSim sim(sc, {}, 5);
  ASSERT_TRUE(sim.Run(sc.max_duration_s + 600.0));
  const auto& tr = sim.tracker();
  ASSERT_TRUE(tr.rescue_ended_s().has_value());
  EXPECT_LT(*tr.completed_s(), 0.5 * sc.max_duration_s);
  EXPECT_EQ(tr.TrueSurvivorsFound(), 11);
  EXPECT_GE(tr.TrueSurvivorsRescued(), 1);
  EXPECT_LE(tr.TrueSurvivorsRescued(), 6);
  const ledger::Verdict v = ledger::Judge(sc, tr, {true, sim.mission_time(), true});
  EXPECT_EQ(v.outcome, ledger::Outcome::kIncomplete);
  int unserved = 0, exhausted = 0;
  for (const auto& r : v.reasons) {
    unserved += r.code == "unserved_report";
    exhausted += r.code == "rescue_exhausted";
    EXPECT_NE(r.code, "timeout") << r.text;
    EXPECT_NE(r.code, "agent_failed") << r.text;
  }
  EXPECT_EQ(unserved, 11 - tr.TrueSurvivorsRescued());
  EXPECT_EQ(exhausted, 1);
}

TEST(MissionSim, AnAnnouncedFailureAndALowBatteryHandTheirAreaBack) {
  // Agent 2 fails and says so; agent 3's battery drains 30 times too fast.
  MissionSim sim(Load("small_3.yaml"), {}, 5);
  physics::ActiveFaults drain;
  drain.battery_drain = 30.0;
  sim.agent(3).SetFaults(drain);
  while (sim.mission_time() < 50.0) sim.Step();
  sim.Fail(2, "test");
  ASSERT_TRUE(sim.Run(2000.0));
  const auto& tr = sim.tracker();
  EXPECT_DOUBLE_EQ(tr.coverage(), 1.0);
  EXPECT_EQ(tr.TrueSurvivorsFound(), 3);
  EXPECT_GE(sim.allocations().size(), 2u) << "one re-allocation per agent handing back";
  EXPECT_EQ(sim.agent(2).brain().mode(), types::Mode::kFailed);
  const auto& last = sim.allocations().back();
  ASSERT_EQ(last.assignments.size(), 1u);
  EXPECT_EQ(last.assignments[0].agent_id, 1);
  for (const auto& [term, leaders] : sim.leaders_by_term()) EXPECT_LE(leaders.size(), 1u);
}

TEST(MissionSim, FaultWindowsCutAMotorAndCrashAnAgent) {
  MissionSim sim(Load("small_3.yaml"), {}, 6);
  types::FaultCommand motor;
  motor.fault_id = 1;
  motor.kind = types::FaultKind::kMotor;
  motor.index = 2;
  motor.magnitude = 0.0;  // cut
  motor.start_mission_s = 60.0;
  ASSERT_TRUE(sim.AddFault(2, motor));
  types::FaultCommand crash;
  crash.fault_id = 2;
  crash.kind = types::FaultKind::kCrash;
  crash.start_mission_s = 70.0;
  ASSERT_TRUE(sim.AddFault(3, crash));
  types::FaultCommand bad = motor;
  bad.fault_id = 3;
  bad.index = 4;  // the quadrotor has rotors 0-3
  EXPECT_FALSE(sim.AddFault(1, bad));
  ASSERT_TRUE(sim.Run(3000.0));
  // A quadrotor cannot fly on three rotors: agent 2 comes down and is failed; agent 3 lands
  // where it is; agent 1 sweeps everything that was left.
  EXPECT_EQ(sim.agent(2).brain().mode(), types::Mode::kFailed);
  EXPECT_EQ(sim.agent(3).brain().mode(), types::Mode::kFailed);
  EXPECT_TRUE(sim.agent(2).vehicle().quadrotor().state().landed ||
              sim.agent(2).vehicle().quadrotor().state().crashed);
  EXPECT_DOUBLE_EQ(sim.tracker().coverage(), 1.0);
  EXPECT_EQ(sim.tracker().TrueSurvivorsFound(), 3);
  types::FaultCommand mute;
  mute.fault_id = 4;
  mute.kind = types::FaultKind::kCommsMute;
  mute.start_mission_s = 10.0;
  mute.duration_s = 5.0;
  ASSERT_TRUE(sim.AddFault(1, mute));
  EXPECT_TRUE(sim.agent(1).CommsMuted(12.0));
  EXPECT_FALSE(sim.agent(1).CommsMuted(15.0));
}

// --- The tracker ---------------------------------------------------------------------------

types::Detection Report(std::uint64_t id, double x, double y, types::AgentId relay = 0) {
  types::Detection d;
  d.detection_id = id;
  d.reporter_id = types::DetectionReporter(id);
  d.relay_id = relay;
  d.p_W = {x, y, 0};
  d.mission_time_s = 10.0;
  return d;
}

TEST(MissionTracker, CountsEachReportOnceAndHonoursTheRelayRule) {
  auto sc = Load("small_3.yaml");
  ledger::MissionTracker tr(sc);
  EXPECT_TRUE(tr.OnDetection(Report(types::MakeDetectionId(1, 1, 1), 60, 240)));
  EXPECT_FALSE(tr.OnDetection(Report(types::MakeDetectionId(1, 1, 1), 60, 240)));
  EXPECT_EQ(tr.duplicate_detections(), 1u);
  // Another agent's report of the same survivor is a second report, not a second survivor.
  EXPECT_TRUE(tr.OnDetection(Report(types::MakeDetectionId(2, 1, 1), 62, 241)));
  EXPECT_EQ(tr.SurvivorsReported(), 1);
  EXPECT_EQ(tr.TrueSurvivorsFound(), 1);
  EXPECT_TRUE(tr.OnDetection(Report(types::MakeDetectionId(2, 1, 2), 10, 10)));
  EXPECT_EQ(tr.FalseReports(), 1);

  sc.comms.leader_relays = true;
  ledger::MissionTracker relayed(sc);
  EXPECT_FALSE(relayed.OnDetection(Report(types::MakeDetectionId(1, 1, 1), 60, 240)));
  EXPECT_EQ(relayed.unrelayed_detections(), 1u);
  EXPECT_TRUE(relayed.OnDetection(Report(types::MakeDetectionId(1, 1, 1), 60, 240, 3)));
}

// A rescuer whose clock is behind the leader's answers a dispatch with an earlier time: the
// revision, not the clock, says which word is later.
TEST(MissionTracker, RescueUpdatesAreOrderedByRevisionNotByTheWritersClocks) {
  auto sc = Load("small_3.yaml");
  ledger::MissionTracker tr(sc);
  types::RescueTask t;
  t.task_id = 7;
  t.issuer_id = 1;
  t.rescuer_id = 2;
  t.term = 3;
  t.revision = 1;
  t.status = types::RescueStatus::kDispatched;
  t.mission_time_s = 100.0;  // the leader's clock
  tr.OnRescue(t);
  types::RescueTask answer = t;
  answer.revision = 2;
  answer.status = types::RescueStatus::kEnRoute;
  answer.mission_time_s = 94.0;  // the rescuer's clock, 6 s behind
  tr.OnRescue(answer);
  EXPECT_EQ(tr.tasks().at(7).status, types::RescueStatus::kEnRoute);
  // The dispatch heard again (a republication of revision 1) does not undo the answer.
  tr.OnRescue(t);
  EXPECT_EQ(tr.tasks().at(7).status, types::RescueStatus::kEnRoute);
  // A new term still wins whatever its revision.
  types::RescueTask again = t;
  again.term = 4;
  again.rescuer_id = 3;
  tr.OnRescue(again);
  EXPECT_EQ(tr.tasks().at(7).rescuer_id, 3);
}

// Every agent of the scenario heard once, landed.
void AllLanded(const mission::Scenario& sc, ledger::MissionTracker* tr) {
  for (const auto& a : sc.agents) {
    types::AgentState s;
    s.agent_id = a.id;
    s.seq = 1;
    s.mode = types::Mode::kLanded;
    tr->OnState(s);
  }
}

TEST(MissionTracker, TheClosestPairIsTakenFromTheStatesMovedOnToOneTime) {
  const auto sc = Load("case_study.yaml");
  ledger::MissionTracker tr(sc);
  EXPECT_TRUE(std::isinf(tr.min_separation_m()));
  std::uint32_t seq = 0;
  const auto state = [&](types::AgentId id, types::Mode mode, double t, Eigen::Vector3d p,
                         Eigen::Vector3d v) {
    types::AgentState s;
    s.agent_id = id;
    s.seq = ++seq;
    s.mode = mode;
    s.mission_time_s = t;
    s.p_W = p;
    s.v_W = v;
    tr.OnState(s);
  };
  // Agent 1 at 100 m flying east at 10 m/s; agent 2, 0.5 s later, 3 m above where 1 is then.
  state(1, types::Mode::kTransit, 10.0, {0, 0, 100}, {10, 0, 0});
  state(2, types::Mode::kTransit, 10.5, {5, 0, 103}, {0, 0, 0});
  EXPECT_NEAR(tr.min_separation_m(), 3.0, 1e-9);
  EXPECT_EQ(tr.closest_a(), 1u);
  EXPECT_EQ(tr.closest_b(), 2u);
  EXPECT_DOUBLE_EQ(tr.closest_s(), 10.5);
  // On the ground, or a state older than a second, says nothing of a separation in the air.
  state(3, types::Mode::kLanded, 12.0, {5, 0, 103}, {0, 0, 0});
  state(4, types::Mode::kTransit, 12.0, {15, 0, 101}, {0, 0, 0});
  EXPECT_NEAR(tr.min_separation_m(), 3.0, 1e-9);
}

TEST(MissionTracker, TheSearchEndsShortOnceSaidSoAndEverySearcherIsDownOrGone) {
  const auto sc = Load("case_study.yaml");  // searchers 1-5
  ledger::MissionTracker tr(sc);
  std::uint32_t seq = 0;
  const auto state = [&](types::AgentId id, types::Mode mode) {
    types::AgentState s;
    s.agent_id = id;
    s.seq = ++seq;
    s.mode = mode;
    tr.OnState(s);
  };
  types::Event exhausted;
  exhausted.source_id = 2;
  exhausted.code = "search_exhausted";
  exhausted.mission_time_s = 290.0;
  for (const auto& a : sc.agents) state(a.id, types::Mode::kLanded);
  tr.OnEvent(exhausted);
  EXPECT_FALSE(tr.search_ended_s()) << "nothing swept: the search has not begun";
  planning::CoverageGrid g(sc.area_W, sc.coverage_cell_m);
  g.RecordLook(planning::Rectangle({-10, -10}, {500, 1010}), 1.0);  // half the area
  types::CoverageState c;
  c.cols = static_cast<std::uint32_t>(g.cols());
  c.rows = static_cast<std::uint32_t>(g.rows());
  c.swept_bits = g.bits();
  c.mission_time_s = 300.0;
  state(3, types::Mode::kReturnToBase);
  tr.OnCoverage(c);
  EXPECT_FALSE(tr.search_ended_s()) << "searcher 3 is still in the air";
  EXPECT_FALSE(tr.MissionComplete());
  tr.SetGone(3, true);
  ASSERT_TRUE(tr.search_ended_s()) << "the last one in the air is gone";
  EXPECT_TRUE(tr.MissionComplete());
  g.RecordLook(planning::Rectangle({-10, -10}, {1010, 1010}), 1.0);  // its sweeps, heard late
  c.swept_bits = g.bits();
  tr.OnCoverage(c);
  EXPECT_TRUE(tr.search_complete_s());
  EXPECT_FALSE(tr.search_ended_s());

  // Every searcher down with half the area swept, and nobody said they were spent: an abort.
  ledger::MissionTracker aborted(sc);
  AllLanded(sc, &aborted);
  g = planning::CoverageGrid(sc.area_W, sc.coverage_cell_m);
  g.RecordLook(planning::Rectangle({-10, -10}, {500, 1010}), 1.0);
  c.swept_bits = g.bits();
  aborted.OnCoverage(c);
  EXPECT_FALSE(aborted.search_ended_s());
  EXPECT_FALSE(aborted.MissionComplete());

  // Out of time rather than out of searchers: ended too once all are down, and says which (a
  // swarm on swapped packs flew on to max_duration_s and the mission never ended).
  types::Event timeout = exhausted;
  timeout.code = "search_timeout";
  timeout.mission_time_s = 3600.0;
  aborted.OnEvent(timeout);
  ASSERT_TRUE(aborted.search_ended_s());
  EXPECT_TRUE(aborted.search_timed_out());
  EXPECT_TRUE(aborted.MissionComplete());
  const ledger::Verdict v = ledger::Judge(sc, aborted, {true, 3700.0, true});
  EXPECT_EQ(v.outcome, ledger::Outcome::kIncomplete);
  ASSERT_FALSE(v.reasons.empty());
  EXPECT_NE(v.reasons[0].text.find("the mission's time ran out"), std::string::npos)
      << v.reasons[0].text;
  EXPECT_FALSE(tr.search_timed_out());
}

TEST(MissionTracker, CompleteOnlyWhenSearchedOutServedAndLanded) {
  const auto sc = Load("case_study.yaml");
  ledger::MissionTracker tr(sc);
  types::CoverageState c;
  planning::CoverageGrid g(sc.area_W, sc.coverage_cell_m);
  g.RecordLook(planning::Rectangle({-10, -10}, {1010, 1010}), 1.0);
  c.cols = static_cast<std::uint32_t>(g.cols());
  c.rows = static_cast<std::uint32_t>(g.rows());
  c.swept_bits = g.bits();
  c.mission_time_s = 200.0;
  AllLanded(sc, &tr);
  EXPECT_FALSE(tr.MissionComplete()) << "not searched yet";
  tr.OnCoverage(c);
  EXPECT_TRUE(tr.MissionComplete());
  EXPECT_EQ(tr.search_complete_s(), 200.0);
  const auto d = Report(types::MakeDetectionId(1, 1, 1), 120, 180, 5);
  tr.OnDetection(d);
  EXPECT_FALSE(tr.MissionComplete()) << "a survivor not served";
  types::RescueTask task;
  task.task_id = 1;
  task.rescuer_id = 6;
  task.detection_ids = {d.detection_id};
  task.status = types::RescueStatus::kArrived;
  task.mission_time_s = 300.0;
  tr.OnRescue(task);
  EXPECT_FALSE(tr.MissionComplete());
  task.status = types::RescueStatus::kDelivered;
  task.mission_time_s = 310.0;
  tr.OnRescue(task);
  EXPECT_TRUE(tr.MissionComplete());
  EXPECT_EQ(tr.TrueSurvivorsRescued(), 1);
  // A stale "arrived" does not undo the delivery.
  task.status = types::RescueStatus::kArrived;
  task.mission_time_s = 305.0;
  tr.OnRescue(task);
  EXPECT_TRUE(tr.MissionComplete());
}

}  // namespace
}  // namespace swarm::sim
