// The flight and operator transition tables: every row walked, every pair outside them
// refused, and the properties a flight must have (an emergency is for good, every state is
// reachable from the ground, and only the ground, a touchdown or an emergency end one).
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "swarm/brain/flight_states.hpp"

namespace swarm::brain {
namespace {

FlightState StateAt(std::size_t i) { return static_cast<FlightState>(i); }
FlightEvent EventAt(std::size_t i) { return static_cast<FlightEvent>(i); }

TEST(FlightStates, EveryRowIsTheOnlyAnswerForItsStateAndEvent) {
  std::set<std::pair<FlightState, FlightEvent>> seen;
  for (const auto& row : FlightTable()) {
    EXPECT_TRUE(seen.insert({row.from, row.event}).second)
        << "two rows for " << ToString(row.from) << " on " << ToString(row.event);
    const auto next = NextFlightState(row.from, row.event);
    ASSERT_TRUE(next.has_value());
    EXPECT_EQ(*next, row.to);
  }
  // Every pair outside the table is refused.
  for (std::size_t s = 0; s < kFlightStateCount; ++s) {
    for (std::size_t e = 0; e < kFlightEventCount; ++e) {
      if (seen.count({StateAt(s), EventAt(e)})) continue;
      EXPECT_FALSE(NextFlightState(StateAt(s), EventAt(e)).has_value())
          << ToString(StateAt(s)) << " on " << ToString(EventAt(e));
    }
  }
}

TEST(FlightStates, AnEmergencyEndsEveryOtherStateForGood) {
  for (std::size_t s = 0; s < kFlightStateCount; ++s) {
    const auto next = NextFlightState(StateAt(s), FlightEvent::kEmergency);
    if (StateAt(s) == FlightState::kEmergency) {
      EXPECT_FALSE(next.has_value());
    } else {
      ASSERT_TRUE(next.has_value()) << ToString(StateAt(s));
      EXPECT_EQ(*next, FlightState::kEmergency);
    }
  }
  for (std::size_t e = 0; e < kFlightEventCount; ++e) {
    EXPECT_FALSE(NextFlightState(FlightState::kEmergency, EventAt(e)).has_value());
  }
}

TEST(FlightStates, EveryStateIsReachableFromTheGroundAndNoneLeadsBackToIt) {
  std::set<FlightState> reached{FlightState::kGround};
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& row : FlightTable()) {
      if (reached.count(row.from) && reached.insert(row.to).second) grew = true;
    }
  }
  EXPECT_EQ(reached.size(), kFlightStateCount);
  for (const auto& row : FlightTable()) EXPECT_NE(row.to, FlightState::kGround);
}

TEST(FlightStates, AFreshPackReadiesOnlyALandedAgentWhichThenFliesAgainOrStaysDown) {
  for (std::size_t s = 0; s < kFlightStateCount; ++s) {
    const auto next = NextFlightState(StateAt(s), FlightEvent::kFreshPack);
    if (StateAt(s) == FlightState::kLanded) {
      EXPECT_EQ(next, FlightState::kReady);
    } else {
      EXPECT_FALSE(next.has_value()) << ToString(StateAt(s));
    }
  }
  EXPECT_EQ(NextFlightState(FlightState::kReady, FlightEvent::kPlanSearch),
            FlightState::kSearchPath);
  EXPECT_EQ(NextFlightState(FlightState::kReady, FlightEvent::kPlanRescue),
            FlightState::kRescuePath);
  EXPECT_EQ(NextFlightState(FlightState::kReady, FlightEvent::kSearchEnded), FlightState::kLanded);
  // On the ground there is no way home to fly.
  EXPECT_FALSE(NextFlightState(FlightState::kReady, FlightEvent::kPlanHome));
}

TEST(FlightStates, ThePlansEndWhereTheirPurposeSays) {
  EXPECT_EQ(NextFlightState(FlightState::kSearchPath, FlightEvent::kSearchEnded),
            FlightState::kLoiter);
  EXPECT_EQ(NextFlightState(FlightState::kToFormation, FlightEvent::kAtSlot),
            FlightState::kFormation);
  EXPECT_EQ(NextFlightState(FlightState::kRescuePath, FlightEvent::kOverCollection),
            FlightState::kDeliver);
  EXPECT_EQ(NextFlightState(FlightState::kHomePath, FlightEvent::kHomeFlown), FlightState::kLand);
  EXPECT_EQ(NextFlightState(FlightState::kLand, FlightEvent::kTouchdown), FlightState::kLanded);
  // A plan's end is not another plan's: a rescue flight is not over at the base.
  EXPECT_FALSE(NextFlightState(FlightState::kRescuePath, FlightEvent::kHomeFlown));
  EXPECT_FALSE(NextFlightState(FlightState::kSearchPath, FlightEvent::kOverCollection));
  // The touchdown cannot be called off but by a re-task.
  EXPECT_FALSE(NextFlightState(FlightState::kLand, FlightEvent::kPlanHome));
  EXPECT_FALSE(NextFlightState(FlightState::kLand, FlightEvent::kPlanRescue));
  for (std::size_t s = 0; s < kFlightStateCount; ++s) {
    EXPECT_EQ(OnAPath(StateAt(s)),
              StateAt(s) == FlightState::kSearchPath || StateAt(s) == FlightState::kToFormation ||
                  StateAt(s) == FlightState::kRescuePath || StateAt(s) == FlightState::kHomePath);
  }
}

// The whole operator table, state by state: where each command leads (kFree..kAbortedHeld);
// `-` is a command refused in that state.
TEST(OperatorStates, EveryCommandFromEveryState) {
  using O = OperatorState;
  using C = OperatorEvent;
  struct Want {
    O from;
    C event;
    std::optional<O> to;
  };
  const std::vector<Want> want = {
      {O::kFree, C::kPause, O::kHeld},
      {O::kFree, C::kResume, std::nullopt},
      {O::kFree, C::kStandDown, O::kStoodDown},
      {O::kFree, C::kAbort, O::kAborted},
      {O::kFree, C::kRetask, O::kFree},
      {O::kHeld, C::kPause, std::nullopt},
      {O::kHeld, C::kResume, O::kFree},
      {O::kHeld, C::kStandDown, O::kStoodDown},
      {O::kHeld, C::kAbort, O::kAborted},
      {O::kHeld, C::kRetask, O::kFree},
      {O::kStoodDown, C::kPause, O::kStoodDownHeld},
      {O::kStoodDown, C::kResume, std::nullopt},
      {O::kStoodDown, C::kStandDown, O::kStoodDown},
      {O::kStoodDown, C::kAbort, O::kAborted},
      {O::kStoodDown, C::kRetask, O::kFree},
      {O::kStoodDownHeld, C::kPause, std::nullopt},
      {O::kStoodDownHeld, C::kResume, O::kStoodDown},
      {O::kStoodDownHeld, C::kStandDown, O::kStoodDown},
      {O::kStoodDownHeld, C::kAbort, O::kAborted},
      {O::kStoodDownHeld, C::kRetask, O::kFree},
      {O::kAborted, C::kPause, O::kAbortedHeld},
      {O::kAborted, C::kResume, std::nullopt},
      {O::kAborted, C::kStandDown, O::kAborted},
      {O::kAborted, C::kAbort, O::kAborted},
      {O::kAborted, C::kRetask, std::nullopt},
      {O::kAbortedHeld, C::kPause, O::kAbortedHeld},
      {O::kAbortedHeld, C::kResume, O::kAborted},
      {O::kAbortedHeld, C::kStandDown, O::kAborted},
      {O::kAbortedHeld, C::kAbort, O::kAborted},
      {O::kAbortedHeld, C::kRetask, std::nullopt},
  };
  ASSERT_EQ(want.size(), kOperatorStateCount * kOperatorEventCount);
  for (const auto& w : want) {
    EXPECT_EQ(NextOperatorState(w.from, w.event), w.to)
        << ToString(w.from) << " on " << ToString(w.event);
  }
}

TEST(OperatorStates, HeldAbortedAndStoodDownAreReadFromTheState) {
  using O = OperatorState;
  EXPECT_FALSE(Held(O::kFree) || Aborted(O::kFree) || StoodDown(O::kFree));
  EXPECT_TRUE(Held(O::kHeld) && !StoodDown(O::kHeld));
  EXPECT_TRUE(StoodDown(O::kStoodDown) && !Held(O::kStoodDown) && !Aborted(O::kStoodDown));
  EXPECT_TRUE(Held(O::kStoodDownHeld) && StoodDown(O::kStoodDownHeld));
  EXPECT_TRUE(Aborted(O::kAborted) && StoodDown(O::kAborted) && !Held(O::kAborted));
  EXPECT_TRUE(Aborted(O::kAbortedHeld) && Held(O::kAbortedHeld));
}

}  // namespace
}  // namespace swarm::brain
