// One drone's process edge: its DDS writers and readers, the mission clock, and the checks no
// single sample shows (claims, duplicate ids, scenario agreement, new-id quotas) around the
// AgentRunner that flies it. Init opens the node; Step is one pass of the loop (hear, fly up to
// the clock, speak); Shutdown says goodbye. Everything the drone decides is the brain's.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "swarm/app/inbox.hpp"
#include "swarm/app/process.hpp"
#include "swarm/comms/id_quota.hpp"
#include "swarm/comms/pubsub.hpp"
#include "swarm/comms/rejections.hpp"
#include "swarm/coordination/claim_screen.hpp"
#include "swarm/coordination/scenario_agreement.hpp"
#include "swarm/sim/runner.hpp"

namespace swarm::agent {

struct AgentOptions {
  int id = 0;
  std::string scenario;
  std::int64_t epoch_unix_ns = 0;  ///< 0: now (unless wait_start)
  double time_scale = 0.0;         ///< 0: the scenario's
  app::DdsOptions dds;
  bool accept_faults = false;
  bool wait_start = false;  ///< wait on the ground for the start command
};

// What the readers queue for the loop.
struct WriterLost {
  comms::WriterKey writer{};
};
struct StateIn {
  types::AgentState state;
  comms::WriterKey writer{};
};
struct ElectionIn {
  types::ElectionMessage message;
  comms::WriterKey writer{};
};
struct DetectionIn {
  types::Detection detection;
  comms::WriterKey writer{};
};
struct Rejected {
  std::string topic;
  std::string why;
};
using Heard = std::variant<StateIn,
                           WriterLost,
                           Rejected,
                           ElectionIn,
                           types::Allocation,
                           types::CoverageState,
                           DetectionIn,
                           types::DetectionAck,
                           types::RescueTask,
                           types::FaultCommand,
                           types::MissionCommand>;

class AgentNode {
 public:
  /// @returns nullptr with *exit_code (kExitUsage, kExitFailure) on failure, said in the log.
  static std::unique_ptr<AgentNode> Init(const AgentOptions& options, int* exit_code);
  /// One pass of the loop at monotonic time now_s. @returns the exit status when the process
  /// must leave (a duplicate id, the odd one out of a scenario disagreement), else nothing.
  std::optional<int> Step(double now_s);
  /// When the next pass is due (the loop's period, never a burst after a late one).
  double NextStepS(double now_s);
  /// On a stop signal: said in the log. @returns the exit status.
  int Shutdown();

 private:
  explicit AgentNode(const AgentOptions& options);
  bool Open(int* exit_code);
  bool OpenWriters(std::string* error);
  bool OpenReaders(std::string* error);
  void SayUp() const;
  std::optional<int> StepWaiting(double now_s);
  std::optional<int> Hear(Heard& h, double now_s, double t);
  std::optional<int> HearState(const StateIn& s, double now_s, double t);
  void HearFault(const types::FaultCommand& f, double t);
  void Speak(double now_s, double t);
  bool MayLeave() const;
  bool IsDuplicate(const types::AgentState& other, double now_s);
  bool Listed(types::AgentId id, const char* topic);
  bool SameScenario(const types::AgentState& peer);
  template <typename Sample, typename... Writer>
  bool Screened(const Sample& sample, const char* topic, const Writer&... writer);
  void Publish();
  void Answer(const types::MissionCommand& c, bool accepted, const std::string& reason, double t);
  void OnCommand(const types::MissionCommand& c);
  void StartOnCommand(const types::MissionCommand& c, double t);
  void ReportRejections(double now_s, double t);
  void CheckMatched(double now_s);
  void TakeAuthenticationFailures();

  AgentOptions o_;
  mission::Scenario scenario_;
  const mission::AgentSpec* spec_ = nullptr;
  comms::NodeConfig config_;
  std::unique_ptr<comms::Node> node_;
  app::Inbox<Heard> inbox_;
  std::unique_ptr<comms::Writer<comms::topics::State>> state_w_;
  std::unique_ptr<comms::Writer<comms::topics::Election>> election_w_;
  std::unique_ptr<comms::Writer<comms::topics::AllocationTopic>> allocation_w_;
  std::unique_ptr<comms::Writer<comms::topics::Coverage>> coverage_w_;
  std::unique_ptr<comms::Writer<comms::topics::DetectionTopic>> detection_w_;
  std::unique_ptr<comms::Writer<comms::topics::Rescue>> rescue_w_;
  std::unique_ptr<comms::Writer<comms::topics::EventTopic>> event_w_;
  std::unique_ptr<comms::Writer<comms::topics::CommandAckTopic>> ack_w_;
  std::unique_ptr<comms::Reader<comms::topics::State>> state_r_;
  std::unique_ptr<comms::Reader<comms::topics::Election>> election_r_;
  std::unique_ptr<comms::Reader<comms::topics::AllocationTopic>> allocation_r_;
  std::unique_ptr<comms::Reader<comms::topics::Coverage>> coverage_r_;
  std::unique_ptr<comms::Reader<comms::topics::DetectionTopic>> detection_r_;
  std::unique_ptr<comms::Reader<comms::topics::DetectionAckTopic>> ack_r_;
  std::unique_ptr<comms::Reader<comms::topics::Rescue>> rescue_r_;
  std::unique_ptr<comms::Reader<comms::topics::Command>> command_r_;
  std::unique_ptr<comms::Reader<comms::topics::Fault>> fault_r_;
  std::optional<app::MissionClock> clock_;  // from the command line, or the start command
  std::uint32_t incarnation_ = 0;
  std::unique_ptr<sim::AgentRunner> runner_;
  int max_steps_ = 1;
  std::map<comms::WriterKey, types::AgentId> writer_agent_;
  double started_s_ = 0.0, next_s_ = 0.0, lag_reported_s_ = -1e9, duplicate_reported_s_ = -1e9;
  types::Mode last_mode_ = types::Mode::kIdle;
  std::uint32_t edge_events_;
  coordination::ClaimScreen screen_;  // what no single sample shows: terms back or out of reach
  comms::RejectionDigest rejections_;
  comms::NewIdQuota detection_quota_;  // how fast one writer may report new survivors
  coordination::ScenarioAgreement agreement_;
  std::optional<int> leave_code_;  // set when this process must leave
  bool muted_ = false;             // a comms fault: the radio says nothing
  brain::Outbox out_;
  std::map<std::uint64_t, types::CommandAck> answered_;         // by command id: re-acked
  std::map<std::uint64_t, types::CommandAck> faults_answered_;  // by fault id, likewise
  int peers_ = 0;
  bool all_matched_ = false;
  double next_match_check_s_ = 0.0, next_waiting_state_s_ = 0.0;
};

}  // namespace swarm::agent
