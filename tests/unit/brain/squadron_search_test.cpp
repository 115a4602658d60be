// Squadron search: slots line abreast, one start, the centralised plan issued once, a slot
// joined at bounded speed, the formation's end, and more searchers than the width fills split
// into formations over bands of the area.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "strategy_fixture.hpp"
#include "swarm/brain/squadron_search.hpp"

namespace swarm::brain {
namespace {

using testing::Area;
using testing::Built;
using testing::ExpectEveryCellOwnedOnce;

TEST(SquadronSearch, SlotsLineAbreastInTheOrderOfTheStartsAndTheSwathsCoverTheArea) {
  std::set<double> offsets;
  double start = -1.0;
  for (types::AgentId id = 1; id <= 4; ++id) {
    Built b(Area("squadron_decentralised"), id);
    SquadronSearch s(b.in, false);
    offsets.insert(s.slot_offset_m());
    const Departure dep = s.Depart();
    ASSERT_EQ(dep.kind, Departure::Kind::kToSlot);
    EXPECT_TRUE(dep.slot_W.isApprox(s.Reference(s.formation_start_s(), nullptr) +
                                    s.slot_offset_m() * s.across()));
    if (start < 0.0) start = s.formation_start_s();
    EXPECT_DOUBLE_EQ(s.formation_start_s(), start) << "one start for all";
    ExpectEveryCellOwnedOnce(s.Initial(), b.grid);
  }
  ASSERT_EQ(offsets.size(), 4u);
  const double spacing = Built(Area("distributed"), 1).in.spacing_m;
  // Two passes of four over the 400 m width: slots drawn in from S to fill it exactly.
  const double passes = std::ceil(400.0 / (4.0 * spacing));
  EXPECT_NEAR(*offsets.rbegin() - *offsets.begin(), 3.0 * 400.0 / (4.0 * passes), 1e-9);
  EXPECT_NEAR(*offsets.rbegin() + *offsets.begin(), 0.0, 1e-9) << "about the reference";
  // The start leaves time to climb to 60 m at 5 m/s and cross to the slot.
  EXPECT_GT(start, 60.0 / 5.0);
}

TEST(SquadronSearch, CentralisedNobodyMovesBeforeTheLeadersPlan) {
  Built b(Area("squadron_centralised"), 2), ref(Area("squadron_decentralised"), 2);
  SquadronSearch s(b.in, true);
  const SquadronSearch decentralised(ref.in, false);
  EXPECT_TRUE(s.Initial().assignments.empty());
  EXPECT_EQ(s.Depart().kind, Departure::Kind::kWait);
  const auto plan = s.PlanToIssue();
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->assignments.size(), 4u);
  // The plan issued at t = 7 s: the formation starts its ready time after it.
  types::Allocation issued = *plan;
  issued.issuer_id = 1;
  issued.mission_time_s = 7.0;
  s.Adopted(issued);
  EXPECT_FALSE(s.PlanToIssue().has_value()) << "issued once";
  EXPECT_EQ(s.Depart().kind, Departure::Kind::kToSlot);
  EXPECT_DOUBLE_EQ(s.formation_start_s(), 7.0 + decentralised.formation_start_s());
}

TEST(SquadronSearch, ASlotIsJoinedAtBoundedSpeedAndTheSweepEnds) {
  Built b(Area("squadron_decentralised"), 1);
  SquadronSearch s(b.in, false);
  const double t0 = s.formation_start_s();
  const auto level = [](const Eigen::Vector2d&) { return 60.0; };
  // A member 300 m from its slot when the formation sets off is brought there at 1.5 x cruise.
  const Eigen::Vector2d slot = s.Reference(t0, nullptr) + s.slot_offset_m() * s.across();
  Eigen::Vector3d vehicle(slot.x() - 300.0, slot.y(), 60.0);
  s.AtFormationStart();
  const double dt = 0.05;
  FormationStep step = s.Fly(t0, dt, vehicle, level);
  EXPECT_FALSE(step.over);
  EXPECT_LE(step.v_W.head<2>().norm(), 1.5 * 10.0 + 1e-9);
  EXPECT_LT((step.p_W - vehicle).norm(), 10.0) << "not the raw slot, hundreds of metres away";
  // After its sweep time the formation is over.
  EXPECT_TRUE(s.Fly(t0 + s.sweep_s() + 1.0, dt, step.p_W, level).over);
}

TEST(SquadronSearch, MoreSearchersThanTheWidthFillsFlyOneFormationPerBandNotBeyondTheArea) {
  // Sixteen searchers over the 600 x 400 m area: line abreast they would be 16 S (about 1 km)
  // wide, legs along x; the width takes ceil(400 / S) of them.
  mission::Scenario sc = Area("squadron_decentralised");  // 1-4 search, 5 rescues
  for (types::AgentId id = 6; id <= 17; ++id) {
    sc.agents.push_back(sc.agents[0]);
    sc.agents.back().id = id;
    sc.agents.back().start_W.x() = 210.0 + 15.0 * id;
  }
  const double spacing = Built(sc, 1).in.spacing_m;
  const int abreast = static_cast<int>(std::ceil(400.0 / spacing - 1e-9));
  ASSERT_GE(16 / abreast, 2) << "the case needs two formations";
  std::map<double, int> members_by_start_x;  // a formation's first reference point: its band
  for (types::AgentId id = 1; id <= 17; ++id) {
    if (id == 5) continue;
    Built b(sc, id);
    SquadronSearch s(b.in, false);
    const Eigen::Vector2d slot = s.Depart().slot_W;
    // Each slot over the area's width, give or take half a swath: not beyond it
    EXPECT_GE(slot.y(), -0.5 * spacing - 1e-9) << "agent " << id;
    EXPECT_LE(slot.y(), 400.0 + 0.5 * spacing + 1e-9) << "agent " << id;
    ++members_by_start_x[std::round(s.Reference(s.formation_start_s(), nullptr).x())];
    ExpectEveryCellOwnedOnce(s.Initial(), b.grid);
    EXPECT_EQ(s.Initial().assignments.size(), 16u);
  }
  ASSERT_EQ(members_by_start_x.size(), static_cast<size_t>(16 / abreast));
  for (const auto& [x, n] : members_by_start_x) {
    EXPECT_GE(n, abreast) << "the formation starting at x = " << x << " fills the width";
  }
  // The bands split the area along the legs: one formation starts in the west half, one in the
  // east.
  EXPECT_LT(members_by_start_x.begin()->first, 300.0);
  EXPECT_GT(members_by_start_x.rbegin()->first, 300.0);
}

}  // namespace
}  // namespace swarm::brain
