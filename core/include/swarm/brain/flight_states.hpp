// An agent's flight as an explicit state machine: the states of a mission's flight (on the
// ground, flying a plan for a purpose, in formation, loitering, delivering, landing, landed, in
// an emergency) and the table of transitions between them, which is the only place they change.
// And the operator's hold on an agent (held, stood down, aborted) as a second table beside it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

namespace swarm::brain {

enum class FlightState : std::uint8_t {
  kGround,       ///< before take-off (hovering where it is if it starts in the air)
  kSearchPath,   ///< flying sweeps (and the transit to them)
  kToFormation,  ///< squadron search: to this agent's slot of the formation's first leg
  kRescuePath,   ///< to a collection of survivors
  kHomePath,     ///< the way home (or down to where the operator lands it)
  kFormation,    ///< squadron search: flying a slot of the formation
  kLoiter,       ///< nothing to search now: hovering
  kDeliver,      ///< over a collection, delivering
  kLand,         ///< the touchdown
  kLanded,
  kReady,      ///< landed at the base on a fresh pack: flies again where work is left
  kEmergency,  ///< landing where it is, for good (failed, crashed, battery critical)
};
constexpr std::size_t kFlightStateCount = 12;

enum class FlightEvent : std::uint8_t {
  kPlanSearch,          ///< sweeps planned
  kPlanFormationStart,  ///< the way to the formation's start planned
  kPlanRescue,          ///< a rescue flight planned
  kPlanHome,            ///< the way home planned (return to base, or land here)
  kSearchEnded,         ///< nothing (more) to sweep
  kAtSlot,              ///< at the formation's start
  kOverCollection,      ///< over the collection
  kHomeFlown,           ///< over the base (or the landing place)
  kTouchdown,
  kFreshPack,  ///< landed, a full pack swapped in at the base
  kEmergency,
};
constexpr std::size_t kFlightEventCount = 11;

const char* ToString(FlightState s);
const char* ToString(FlightEvent e);

struct FlightTransition {
  FlightState from;
  FlightEvent event;
  FlightState to;
};

constexpr std::size_t kFlightTransitionCount = 41;
/// Every allowed transition; an event not in the table from a state is a programmer error.
const std::array<FlightTransition, kFlightTransitionCount>& FlightTable();
/// The state `event` leads to from `from`, if the table allows it.
std::optional<FlightState> NextFlightState(FlightState from, FlightEvent event);
/// Flying a plan (one of the path states).
bool OnAPath(FlightState s);

/// The operator's hold on an agent: free, or stood down (returned or landed by command: it
/// takes nothing new until re-tasked), or the mission aborted; each of them also on hold
/// (frozen where it is) or not.
enum class OperatorState : std::uint8_t {
  kFree,
  kHeld,
  kStoodDown,
  kStoodDownHeld,
  kAborted,
  kAbortedHeld,
};
constexpr std::size_t kOperatorStateCount = 6;

enum class OperatorEvent : std::uint8_t { kPause, kResume, kStandDown, kAbort, kRetask };
constexpr std::size_t kOperatorEventCount = 5;

const char* ToString(OperatorState s);
const char* ToString(OperatorEvent e);

struct OperatorTransition {
  OperatorState from;
  OperatorEvent event;
  OperatorState to;
};

constexpr std::size_t kOperatorTransitionCount = 23;
/// Every allowed transition; a command missing from a state is refused.
const std::array<OperatorTransition, kOperatorTransitionCount>& OperatorTable();
std::optional<OperatorState> NextOperatorState(OperatorState from, OperatorEvent event);
bool Held(OperatorState s);
bool Aborted(OperatorState s);
/// Stood down or aborted: the agent takes nothing new.
bool StoodDown(OperatorState s);

}  // namespace swarm::brain
