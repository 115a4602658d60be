// The ground station's ears: a reader for every topic it records, each sample (or rejection, or
// a writer's silence) queued as an Incoming for the run loop, stamped on the monotonic clock.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "swarm/app/inbox.hpp"
#include "swarm/comms/pubsub.hpp"

namespace swarm::gs {

/// One thing heard, as the run loop takes it from the inbox.
struct Incoming {
  std::string topic;
  double t_s = 0.0;       // monotonic
  nlohmann::json sample;  // the record's form; the reason for a rejection; null for a loss
  std::optional<types::AgentState> state;
  std::optional<types::ElectionMessage> election;
  std::optional<types::CoverageState> coverage;
  std::optional<types::Detection> detection;
  std::optional<types::RescueTask> rescue;
  std::optional<types::Event> event;
  std::optional<types::CommandAck> command_ack;
  bool writer_lost = false;
  bool rejected = false;
  comms::WriterKey writer{};
};

/// Readers for every topic the ground station records.
class Listeners {
 public:
  Listeners(comms::Node* node, app::Inbox<Incoming>* inbox) : node_(node), inbox_(inbox) {}

  bool Start(std::string* error);
  /// Agents silent for the state lease: a writer_lost record each.
  void PollSilence();
  /// Agents' detection writers matched: each one's transient-local history is on its way.
  int DetectionWriters() const;
  /// Each reader's counters, by topic.
  nlohmann::json Counters() const;

 private:
  template <typename Topic>
  bool Add(std::unique_ptr<comms::Reader<Topic>>* reader, std::string* error);

  comms::Node* node_;
  app::Inbox<Incoming>* inbox_;
  std::unique_ptr<comms::Reader<comms::topics::State>> state_;
  std::unique_ptr<comms::Reader<comms::topics::Election>> election_;
  std::unique_ptr<comms::Reader<comms::topics::AllocationTopic>> allocation_;
  std::unique_ptr<comms::Reader<comms::topics::Coverage>> coverage_;
  std::unique_ptr<comms::Reader<comms::topics::DetectionTopic>> detection_;
  std::unique_ptr<comms::Reader<comms::topics::DetectionAckTopic>> detection_ack_;
  std::unique_ptr<comms::Reader<comms::topics::Rescue>> rescue_;
  std::unique_ptr<comms::Reader<comms::topics::CommandAckTopic>> command_ack_;
  std::unique_ptr<comms::Reader<comms::topics::EventTopic>> event_;
};

}  // namespace swarm::gs
