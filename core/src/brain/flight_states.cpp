// The transition tables of an agent's flight and of the operator's hold on it.
#include "swarm/brain/flight_states.hpp"

namespace swarm::brain {
namespace {

using S = FlightState;
using E = FlightEvent;

constexpr std::array<FlightTransition, kFlightTransitionCount> kFlight{{
    // Sweeps: planned at take-off, on a new allocation, a re-sweep, a takeover or a re-task
    // (from anywhere but a rescue or an emergency: a re-task may call a searcher back).
    {S::kGround, E::kPlanSearch, S::kSearchPath},
    {S::kSearchPath, E::kPlanSearch, S::kSearchPath},
    {S::kToFormation, E::kPlanSearch, S::kSearchPath},
    {S::kFormation, E::kPlanSearch, S::kSearchPath},
    {S::kLoiter, E::kPlanSearch, S::kSearchPath},
    {S::kHomePath, E::kPlanSearch, S::kSearchPath},
    {S::kLand, E::kPlanSearch, S::kSearchPath},
    {S::kLanded, E::kPlanSearch, S::kSearchPath},
    {S::kReady, E::kPlanSearch, S::kSearchPath},
    {S::kSearchPath, E::kSearchEnded, S::kLoiter},
    {S::kLoiter, E::kSearchEnded, S::kLoiter},
    // Squadron search.
    {S::kGround, E::kPlanFormationStart, S::kToFormation},
    {S::kToFormation, E::kAtSlot, S::kFormation},
    // Rescue: from the ground, after a delivery, or back at the base for the next task.
    {S::kGround, E::kPlanRescue, S::kRescuePath},
    {S::kDeliver, E::kPlanRescue, S::kRescuePath},
    {S::kLanded, E::kPlanRescue, S::kRescuePath},
    {S::kReady, E::kPlanRescue, S::kRescuePath},
    {S::kRescuePath, E::kOverCollection, S::kDeliver},
    // Home: from anything airborne but the touchdown and an emergency (return to base, low
    // battery, the search over, a task gone, the operator's land where it is).
    {S::kGround, E::kPlanHome, S::kHomePath},
    {S::kSearchPath, E::kPlanHome, S::kHomePath},
    {S::kToFormation, E::kPlanHome, S::kHomePath},
    {S::kRescuePath, E::kPlanHome, S::kHomePath},
    {S::kHomePath, E::kPlanHome, S::kHomePath},
    {S::kFormation, E::kPlanHome, S::kHomePath},
    {S::kLoiter, E::kPlanHome, S::kHomePath},
    {S::kDeliver, E::kPlanHome, S::kHomePath},
    {S::kHomePath, E::kHomeFlown, S::kLand},
    {S::kLand, E::kTouchdown, S::kLanded},
    // A fresh pack at the base: ready to fly again; back to landed once nothing is left to fly.
    {S::kLanded, E::kFreshPack, S::kReady},
    {S::kReady, E::kSearchEnded, S::kLanded},
    // An emergency ends every other state, for good.
    {S::kGround, E::kEmergency, S::kEmergency},
    {S::kSearchPath, E::kEmergency, S::kEmergency},
    {S::kToFormation, E::kEmergency, S::kEmergency},
    {S::kRescuePath, E::kEmergency, S::kEmergency},
    {S::kHomePath, E::kEmergency, S::kEmergency},
    {S::kFormation, E::kEmergency, S::kEmergency},
    {S::kLoiter, E::kEmergency, S::kEmergency},
    {S::kDeliver, E::kEmergency, S::kEmergency},
    {S::kLand, E::kEmergency, S::kEmergency},
    {S::kLanded, E::kEmergency, S::kEmergency},
    {S::kReady, E::kEmergency, S::kEmergency},
}};

using O = OperatorState;
using C = OperatorEvent;

constexpr std::array<OperatorTransition, kOperatorTransitionCount> kOperator{{
    {O::kFree, C::kPause, O::kHeld},
    {O::kFree, C::kStandDown, O::kStoodDown},
    {O::kFree, C::kAbort, O::kAborted},
    {O::kFree, C::kRetask, O::kFree},
    {O::kHeld, C::kResume, O::kFree},
    {O::kHeld, C::kStandDown, O::kStoodDown},  // standing down lifts the hold
    {O::kHeld, C::kAbort, O::kAborted},
    {O::kHeld, C::kRetask, O::kFree},
    {O::kStoodDown, C::kPause, O::kStoodDownHeld},
    {O::kStoodDown, C::kStandDown, O::kStoodDown},
    {O::kStoodDown, C::kAbort, O::kAborted},
    {O::kStoodDown, C::kRetask, O::kFree},
    {O::kStoodDownHeld, C::kResume, O::kStoodDown},
    {O::kStoodDownHeld, C::kStandDown, O::kStoodDown},
    {O::kStoodDownHeld, C::kAbort, O::kAborted},
    {O::kStoodDownHeld, C::kRetask, O::kFree},
    // Aborted is for good: no re-task; standing down again keeps it aborted.
    {O::kAborted, C::kPause, O::kAbortedHeld},
    {O::kAborted, C::kStandDown, O::kAborted},
    {O::kAborted, C::kAbort, O::kAborted},
    {O::kAbortedHeld, C::kResume, O::kAborted},
    {O::kAbortedHeld, C::kStandDown, O::kAborted},
    {O::kAbortedHeld, C::kAbort, O::kAborted},
    {O::kAbortedHeld, C::kPause, O::kAbortedHeld},
}};

}  // namespace

const char* ToString(FlightState s) {
  switch (s) {
    case S::kGround:
      return "ground";
    case S::kSearchPath:
      return "search_path";
    case S::kToFormation:
      return "to_formation";
    case S::kRescuePath:
      return "rescue_path";
    case S::kHomePath:
      return "home_path";
    case S::kFormation:
      return "formation";
    case S::kLoiter:
      return "loiter";
    case S::kDeliver:
      return "deliver";
    case S::kLand:
      return "land";
    case S::kLanded:
      return "landed";
    case S::kReady:
      return "ready";
    case S::kEmergency:
      return "emergency";
  }
  return "?";
}

const char* ToString(FlightEvent e) {
  switch (e) {
    case E::kPlanSearch:
      return "plan_search";
    case E::kPlanFormationStart:
      return "plan_formation_start";
    case E::kPlanRescue:
      return "plan_rescue";
    case E::kPlanHome:
      return "plan_home";
    case E::kSearchEnded:
      return "search_ended";
    case E::kAtSlot:
      return "at_slot";
    case E::kOverCollection:
      return "over_collection";
    case E::kHomeFlown:
      return "home_flown";
    case E::kTouchdown:
      return "touchdown";
    case E::kFreshPack:
      return "fresh_pack";
    case E::kEmergency:
      return "emergency";
  }
  return "?";
}

const std::array<FlightTransition, kFlightTransitionCount>& FlightTable() { return kFlight; }

std::optional<FlightState> NextFlightState(FlightState from, FlightEvent event) {
  for (const auto& row : kFlight) {
    if (row.from == from && row.event == event) return row.to;
  }
  return std::nullopt;
}

bool OnAPath(FlightState s) {
  return s == S::kSearchPath || s == S::kToFormation || s == S::kRescuePath || s == S::kHomePath;
}

const char* ToString(OperatorState s) {
  switch (s) {
    case O::kFree:
      return "free";
    case O::kHeld:
      return "held";
    case O::kStoodDown:
      return "stood_down";
    case O::kStoodDownHeld:
      return "stood_down_held";
    case O::kAborted:
      return "aborted";
    case O::kAbortedHeld:
      return "aborted_held";
  }
  return "?";
}

const char* ToString(OperatorEvent e) {
  switch (e) {
    case C::kPause:
      return "pause";
    case C::kResume:
      return "resume";
    case C::kStandDown:
      return "stand_down";
    case C::kAbort:
      return "abort";
    case C::kRetask:
      return "retask";
  }
  return "?";
}

const std::array<OperatorTransition, kOperatorTransitionCount>& OperatorTable() {
  return kOperator;
}

std::optional<OperatorState> NextOperatorState(OperatorState from, OperatorEvent event) {
  for (const auto& row : kOperator) {
    if (row.from == from && row.event == event) return row.to;
  }
  return std::nullopt;
}

bool Held(OperatorState s) {
  return s == O::kHeld || s == O::kStoodDownHeld || s == O::kAbortedHeld;
}

bool Aborted(OperatorState s) { return s == O::kAborted || s == O::kAbortedHeld; }

bool StoodDown(OperatorState s) { return s != O::kFree && s != O::kHeld; }

}  // namespace swarm::brain
