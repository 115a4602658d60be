// What an operator command does to one agent: see operator_commands.hpp.
#include "swarm/brain/operator_commands.hpp"

namespace swarm::brain {

namespace {

using K = types::CommandKind;

CommandDecision Refuse(const char* why) { return {CommandAction::kNone, {false, why}}; }

CommandDecision Answer(CommandAction action, const char* what = "") {
  return {action, {true, what}};
}

bool Landing(const CommandSituation& s) {
  return s.flight == FlightState::kLand || s.flight == FlightState::kLanded;
}

// Home: already on the ground, already on its way (sent by the operator before), or flown.
CommandDecision Home(bool abort, const CommandSituation& s) {
  CommandDecision d = Answer(CommandAction::kHome);
  d.abort = abort;
  if (s.landed && (s.flight == FlightState::kGround || s.flight == FlightState::kLanded ||
                   s.flight == FlightState::kReady)) {
    d.on_ground = true;
    d.reply.reason = "on the ground";
  } else if (Landing(s) || (StoodDown(s.op) && s.going_home)) {
    d.reply.reason = "already returning or landing";
  } else {
    d.fly = true;
  }
  return d;
}

CommandDecision Land(const CommandSituation& s) {
  CommandDecision d = Answer(CommandAction::kLand);
  if (s.landed) {
    d.on_ground = true;
    d.reply.reason = "on the ground";
  } else if (Landing(s) || (OnAPath(s.flight) && s.landing_path)) {
    d.reply.reason = "already landing";
  } else {
    d.fly = true;
  }
  return d;
}

// A searcher's region: at least a triangle, finite, its centre in the area.
CommandDecision Retask(const types::Region& region, const CommandSituation& s) {
  if (!NextOperatorState(s.op, OperatorEvent::kRetask)) return Refuse("the mission is aborted");
  if (s.role != types::Role::kSearch) return Refuse("a rescuer carries no sensor");
  const auto& r = region.vertices_W;
  if (r.size() < 3) return Refuse("the region needs at least 3 vertices");
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& p : r) {
    if (!p.allFinite()) return Refuse("a region vertex is not finite");
    centroid += p;
  }
  centroid /= static_cast<double>(r.size());
  if (s.area == nullptr || !planning::Contains(*s.area, centroid)) {
    return Refuse("the region is outside the area");
  }
  CommandDecision d = Answer(CommandAction::kRetask);
  d.centroid_W = centroid;
  return d;
}

}  // namespace

CommandDecision DecideCommand(const types::MissionCommand& c, const CommandSituation& s) {
  if (c.kind == K::kStart) return Refuse("start is handled by the agent process");
  if (s.flight == FlightState::kEmergency) return Refuse("failed: making an emergency landing");
  switch (c.kind) {
    case K::kPause:
      return Held(s.op) ? Answer(CommandAction::kNone, "already on hold")
                        : Answer(CommandAction::kHold);
    case K::kResume:
      return Held(s.op) ? Answer(CommandAction::kResume) : Refuse("not on hold");
    case K::kAbort:
    case K::kReturnToBase:
      return Home(c.kind == K::kAbort, s);
    case K::kLand:
      return Land(s);
    case K::kRetask:
      return Retask(c.region, s);
    case K::kStart:
      break;
  }
  return Refuse("unknown command");
}

}  // namespace swarm::brain
