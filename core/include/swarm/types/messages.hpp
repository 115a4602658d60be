// Plain core types for everything agents exchange; the DDS edge converts them to and from IDL.
//
// Frames and units follow idl/swarm.idl: world frame W is ENU in metres, attitude quaternions
// rotate the body frame B (FLU) into W, times are mission seconds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace swarm::types {

using AgentId = std::uint16_t;
/// Agent id 0: "nobody" as a leader, "everyone" as a command target.
constexpr AgentId kNoAgent = 0;
/// The highest election term a sample may carry. An honest swarm moves one term per election,
/// so this is never reached; a forged term near 2^32 would make the next election wrap to 0.
constexpr std::uint32_t kMaxTerm = 1u << 30;
/// Mission seconds per wall second: the one range every process, file and command accepts.
constexpr double kMinTimeScale = 0.01;
constexpr double kMaxTimeScale = 1000.0;
constexpr bool ValidTimeScale(double s) { return s >= kMinTimeScale && s <= kMaxTimeScale; }

enum class Role : std::uint8_t { kSearch, kRescue };

enum class Mode : std::uint8_t {
  kIdle,
  kStaticHold,  ///< pose held kinematically at the start point; no flight dynamics simulated
  kTakeoff,
  kTransit,
  kSearch,
  kRescue,
  kReturnToBase,
  kLanding,
  kLanded,
  kFailed,
  kHold,  ///< on hold by operator command: hovering where it is (on the ground: staying there)
};

enum class SearchPattern : std::uint8_t {
  kNone,
  kParallelTrack,
  kCreepingLine,
  kExpandingSquare,
  kSector,
  kTrackLine,
  kContour,
};

/// Simple polygon in W, counter-clockwise, not closed.
struct Region {
  std::vector<Eigen::Vector2d> vertices_W;
  bool operator==(const Region& o) const { return vertices_W == o.vertices_W; }
};

/// One agent's periodic state; it is also the agent's heartbeat.
/// Equal, or both NaN: NaN is "unknown" (a battery not simulated), and two unknowns are the
/// same state.
inline bool SameOrUnknown(double a, double b) { return a == b || (a != a && b != b); }

struct AgentState {
  AgentId agent_id = kNoAgent;
  std::uint32_t incarnation = 0;
  std::uint32_t seq = 0;
  double mission_time_s = 0.0;
  Role role = Role::kSearch;
  Mode mode = Mode::kIdle;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  double battery_soc = 1.0;
  double battery_voltage_v = 0.0;
  double health = 1.0;
  std::uint32_t term = 0;
  AgentId leader_id = kNoAgent;
  std::uint32_t allocation_version = 0;
  /// Survivor reports this agent must still get acknowledged (its own, or relayed as leader):
  /// the mission is not over while anyone holds one.
  std::uint32_t unacked_reports = 0;
  /// The digest of the scenario file this agent flies (mission::Scenario::digest).
  std::uint64_t scenario_digest = 0;
  /// The velocity its plan flies on at, moving now or held (zero: nothing to fly but where it
  /// is). What its velocity does not tell of a hover about to set off: peers see it coming.
  Eigen::Vector3d onward_v_W = Eigen::Vector3d::Zero();

  bool operator==(const AgentState& o) const {
    return agent_id == o.agent_id && incarnation == o.incarnation && seq == o.seq &&
           mission_time_s == o.mission_time_s && role == o.role && mode == o.mode && p_W == o.p_W &&
           v_W == o.v_W && q_WB.coeffs() == o.q_WB.coeffs() &&
           SameOrUnknown(battery_soc, o.battery_soc) &&
           SameOrUnknown(battery_voltage_v, o.battery_voltage_v) && health == o.health &&
           term == o.term && leader_id == o.leader_id &&
           allocation_version == o.allocation_version && unacked_reports == o.unacked_reports &&
           scenario_digest == o.scenario_digest && onward_v_W == o.onward_v_W;
  }
};

enum class ElectionKind : std::uint8_t { kRequestVote, kVote, kLeader, kPreVote, kPreVoteReply };

struct ElectionMessage {
  AgentId sender_id = kNoAgent;
  ElectionKind kind = ElectionKind::kRequestVote;
  std::uint32_t term = 0;
  AgentId candidate_id = kNoAgent;
  bool granted = false;
  double score = 0.0;
  double mission_time_s = 0.0;
  bool operator==(const ElectionMessage& o) const {
    return sender_id == o.sender_id && kind == o.kind && term == o.term &&
           candidate_id == o.candidate_id && granted == o.granted && score == o.score &&
           mission_time_s == o.mission_time_s;
  }
};

struct AreaAssignment {
  AgentId agent_id = kNoAgent;
  SearchPattern pattern = SearchPattern::kNone;
  std::vector<Region> regions;
  bool operator==(const AreaAssignment& o) const {
    return agent_id == o.agent_id && pattern == o.pattern && regions == o.regions;
  }
};

struct Allocation {
  AgentId issuer_id = kNoAgent;
  std::uint32_t term = 0;
  std::uint32_t version = 0;
  double mission_time_s = 0.0;
  std::vector<AreaAssignment> assignments;
  bool operator==(const Allocation& o) const {
    return issuer_id == o.issuer_id && term == o.term && version == o.version &&
           mission_time_s == o.mission_time_s && assignments == o.assignments;
  }
};

/// Everything one agent swept, as a bitset over the mission's coverage grid.
struct CoverageState {
  AgentId agent_id = kNoAgent;
  std::uint32_t seq = 0;
  double mission_time_s = 0.0;
  Eigen::Vector2d origin_W = Eigen::Vector2d::Zero();
  double cell_size_m = 0.0;
  std::uint32_t cols = 0;
  std::uint32_t rows = 0;
  /// Bytes [first_byte, first_byte + size) of the bitset, LSB first: the whole of it in a
  /// snapshot, a window around the sender's own new sweeps otherwise.
  std::vector<std::uint8_t> swept_bits;
  std::uint32_t first_byte = 0;
  std::size_t BitsetBytes() const {
    return static_cast<std::size_t>((static_cast<std::uint64_t>(cols) * rows + 7) / 8);
  }
  bool IsSnapshot() const { return first_byte == 0 && swept_bits.size() == BitsetBytes(); }
  bool operator==(const CoverageState& o) const {
    return agent_id == o.agent_id && seq == o.seq && mission_time_s == o.mission_time_s &&
           origin_W == o.origin_W && cell_size_m == o.cell_size_m && cols == o.cols &&
           rows == o.rows && swept_bits == o.swept_bits && first_byte == o.first_byte;
  }
};

/// Builds a detection id unique across the swarm and across restarts of one agent.
constexpr std::uint64_t MakeDetectionId(AgentId reporter,
                                        std::uint32_t incarnation,
                                        std::uint32_t counter) {
  return (static_cast<std::uint64_t>(reporter) << 48) |
         (static_cast<std::uint64_t>(incarnation & 0xFFFFu) << 32) | counter;
}
constexpr AgentId DetectionReporter(std::uint64_t detection_id) {
  return static_cast<AgentId>(detection_id >> 48);
}

struct Detection {
  std::uint64_t detection_id = 0;
  AgentId reporter_id = kNoAgent;
  AgentId relay_id = kNoAgent;
  double mission_time_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double confidence = 0.0;
  std::uint32_t looks = 0;
  bool operator==(const Detection& o) const {
    return detection_id == o.detection_id && reporter_id == o.reporter_id &&
           relay_id == o.relay_id && mission_time_s == o.mission_time_s && p_W == o.p_W &&
           confidence == o.confidence && looks == o.looks;
  }
};

struct DetectionAck {
  std::uint64_t detection_id = 0;
  AgentId acker_id = kNoAgent;
  double mission_time_s = 0.0;
  bool operator==(const DetectionAck& o) const {
    return detection_id == o.detection_id && acker_id == o.acker_id &&
           mission_time_s == o.mission_time_s;
  }
};

enum class RescueStatus : std::uint8_t { kDispatched, kEnRoute, kArrived, kDelivered, kAborted };

struct RescueTask {
  std::uint32_t task_id = 0;
  AgentId issuer_id = kNoAgent;
  AgentId rescuer_id = kNoAgent;
  std::uint32_t term = 0;
  /// One more than the revision of the last update its writer knew of: updates of a task by
  /// different agents are ordered without comparing their clocks.
  std::uint32_t revision = 0;
  RescueStatus status = RescueStatus::kDispatched;
  double mission_time_s = 0.0;
  Eigen::Vector2d center_W = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
  double flight_level_m = 0.0;
  std::vector<std::uint64_t> detection_ids;
  bool operator==(const RescueTask& o) const {
    return task_id == o.task_id && issuer_id == o.issuer_id && rescuer_id == o.rescuer_id &&
           term == o.term && revision == o.revision && status == o.status &&
           mission_time_s == o.mission_time_s && center_W == o.center_W && radius_m == o.radius_m &&
           flight_level_m == o.flight_level_m && detection_ids == o.detection_ids;
  }
};

enum class CommandKind : std::uint8_t {
  kStart,
  kAbort,
  kReturnToBase,
  kLand,
  kRetask,
  kPause,
  kResume,
};

struct MissionCommand {
  AgentId target_id = kNoAgent;  ///< kNoAgent: every agent
  std::uint64_t command_id = 0;
  CommandKind kind = CommandKind::kStart;
  std::int64_t epoch_unix_ns = 0;
  double time_scale = 1.0;
  Region region;
  bool operator==(const MissionCommand& o) const {
    return target_id == o.target_id && command_id == o.command_id && kind == o.kind &&
           epoch_unix_ns == o.epoch_unix_ns && time_scale == o.time_scale && region == o.region;
  }
};

struct CommandAck {
  AgentId agent_id = kNoAgent;
  std::uint64_t command_id = 0;
  bool accepted = false;
  std::string reason;
  double mission_time_s = 0.0;
  bool operator==(const CommandAck& o) const {
    return agent_id == o.agent_id && command_id == o.command_id && accepted == o.accepted &&
           reason == o.reason && mission_time_s == o.mission_time_s;
  }
};

enum class FaultKind : std::uint8_t { kMotor, kBatteryDrain, kSensorNoise, kCommsMute, kCrash };

struct FaultCommand {
  AgentId target_id = kNoAgent;
  std::uint64_t fault_id = 0;
  FaultKind kind = FaultKind::kMotor;
  std::uint16_t index = 0;
  double magnitude = 0.0;
  double start_mission_s = 0.0;
  double duration_s = 0.0;  ///< <= 0: until the end of the mission
  bool operator==(const FaultCommand& o) const {
    return target_id == o.target_id && fault_id == o.fault_id && kind == o.kind &&
           index == o.index && magnitude == o.magnitude && start_mission_s == o.start_mission_s &&
           duration_s == o.duration_s;
  }
};

enum class Severity : std::uint8_t { kInfo, kWarning, kAlarm };

struct Event {
  AgentId source_id = kNoAgent;
  std::uint32_t seq = 0;
  double mission_time_s = 0.0;
  Severity severity = Severity::kInfo;
  std::string code;
  std::string text;
  /// Where it happened in W (a sighting, a landing); NaN when nowhere in particular.
  Eigen::Vector3d p_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  bool operator==(const Event& o) const {
    const bool same_p = (p_W.array().isNaN().all() && o.p_W.array().isNaN().all()) || p_W == o.p_W;
    return source_id == o.source_id && seq == o.seq && mission_time_s == o.mission_time_s &&
           severity == o.severity && code == o.code && text == o.text && same_p;
  }
};

/// Short lower-case names for logs, the console and JSON.
const char* ToString(Role role);
const char* ToString(Mode mode);
const char* ToString(SearchPattern pattern);
const char* ToString(RescueStatus status);
const char* ToString(CommandKind kind);
const char* ToString(FaultKind kind);
const char* ToString(Severity severity);
const char* ToString(ElectionKind kind);

}  // namespace swarm::types
