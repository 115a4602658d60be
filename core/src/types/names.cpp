// Names of the core enums, as shown in logs, the console and JSON records.
#include "swarm/types/messages.hpp"

namespace swarm::types {

const char* ToString(Role role) {
  switch (role) {
    case Role::kSearch:
      return "search";
    case Role::kRescue:
      return "rescue";
  }
  return "?";
}

const char* ToString(Mode mode) {
  switch (mode) {
    case Mode::kIdle:
      return "idle";
    case Mode::kStaticHold:
      return "static_hold";
    case Mode::kTakeoff:
      return "takeoff";
    case Mode::kTransit:
      return "transit";
    case Mode::kSearch:
      return "search";
    case Mode::kRescue:
      return "rescue";
    case Mode::kReturnToBase:
      return "return_to_base";
    case Mode::kLanding:
      return "landing";
    case Mode::kLanded:
      return "landed";
    case Mode::kFailed:
      return "failed";
    case Mode::kHold:
      return "hold";
  }
  return "?";
}

const char* ToString(SearchPattern pattern) {
  switch (pattern) {
    case SearchPattern::kNone:
      return "none";
    case SearchPattern::kParallelTrack:
      return "parallel_track";
    case SearchPattern::kCreepingLine:
      return "creeping_line";
    case SearchPattern::kExpandingSquare:
      return "expanding_square";
    case SearchPattern::kSector:
      return "sector";
    case SearchPattern::kTrackLine:
      return "track_line";
    case SearchPattern::kContour:
      return "contour";
  }
  return "?";
}

const char* ToString(RescueStatus status) {
  switch (status) {
    case RescueStatus::kDispatched:
      return "dispatched";
    case RescueStatus::kEnRoute:
      return "en_route";
    case RescueStatus::kArrived:
      return "arrived";
    case RescueStatus::kDelivered:
      return "delivered";
    case RescueStatus::kAborted:
      return "aborted";
  }
  return "?";
}

const char* ToString(CommandKind kind) {
  switch (kind) {
    case CommandKind::kStart:
      return "start";
    case CommandKind::kAbort:
      return "abort";
    case CommandKind::kReturnToBase:
      return "return_to_base";
    case CommandKind::kLand:
      return "land";
    case CommandKind::kRetask:
      return "retask";
    case CommandKind::kPause:
      return "pause";
    case CommandKind::kResume:
      return "resume";
  }
  return "?";
}

const char* ToString(FaultKind kind) {
  switch (kind) {
    case FaultKind::kMotor:
      return "motor";
    case FaultKind::kBatteryDrain:
      return "battery_drain";
    case FaultKind::kSensorNoise:
      return "sensor_noise";
    case FaultKind::kCommsMute:
      return "comms_mute";
    case FaultKind::kCrash:
      return "crash";
  }
  return "?";
}

const char* ToString(Severity severity) {
  switch (severity) {
    case Severity::kInfo:
      return "info";
    case Severity::kWarning:
      return "warning";
    case Severity::kAlarm:
      return "alarm";
  }
  return "?";
}

const char* ToString(ElectionKind kind) {
  switch (kind) {
    case ElectionKind::kRequestVote:
      return "request_vote";
    case ElectionKind::kVote:
      return "vote";
    case ElectionKind::kLeader:
      return "leader";
    case ElectionKind::kPreVote:
      return "pre_vote";
    case ElectionKind::kPreVoteReply:
      return "pre_vote_reply";
  }
  return "?";
}

}  // namespace swarm::types
