// What an operator command does to one agent, decided from where the agent stands: refused
// (and why), answered with nothing to do ("already on hold", "on the ground"), or an action the
// brain carries out (hold, resume, home, abort, land where it is, re-task). Pure: the brain
// gives it the agent's situation before the command and executes what it decides; the
// operator's hold itself changes along OperatorTable().
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "swarm/brain/flight_states.hpp"
#include "swarm/brain/io.hpp"
#include "swarm/planning/geometry.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::brain {

/// The agent as a command finds it.
struct CommandSituation {
  FlightState flight = FlightState::kGround;
  OperatorState op = OperatorState::kFree;
  types::Role role = types::Role::kSearch;
  bool landed = true;                       ///< on the ground (the vehicle's word)
  bool going_home = false;                  ///< on its way home (or told to)
  bool landing_path = false;                ///< the path it follows now ends in a landing
  const planning::Polygon* area = nullptr;  ///< the search area, for a re-task's region
};

enum class CommandAction : std::uint8_t {
  kNone,    ///< nothing done: the reply says whether it was accepted, and why
  kHold,    ///< hold where it is
  kResume,  ///< resume from the hold
  kHome,    ///< stand down and return to base (abort: and the mission is aborted)
  kLand,    ///< stand down and land where it is
  kRetask,  ///< sweep the region's uncovered part first (centroid_W: the region's centre)
};

struct CommandDecision {
  CommandAction action = CommandAction::kNone;
  CommandReply reply;
  bool abort = false;  ///< kHome: the operator aborts the mission
  /// kHome, kLand: the flight to begin (false: on the ground, or already on its way).
  bool fly = false;
  bool on_ground = false;  ///< kHome, kLand: it is on the ground already
  Eigen::Vector2d centroid_W = Eigen::Vector2d::Zero();  ///< kRetask
};

/// The decision on command `c` for an agent in situation `s`. Start is the edge's (it sets the
/// mission clock) and is refused here, as is everything during an emergency landing.
CommandDecision DecideCommand(const types::MissionCommand& c, const CommandSituation& s);

}  // namespace swarm::brain
