// Squadron search: slots line abreast, one start, the centralised plan issued once, a slot
// joined at bounded speed, and the formation's end.
#include <gtest/gtest.h>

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
  EXPECT_NEAR(*offsets.rbegin() - *offsets.begin(), 3.0 * spacing, 1e-9);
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

}  // namespace
}  // namespace swarm::brain
