// The ground station's readers: see listeners.hpp.
#include "listeners.hpp"

#include <type_traits>

#include "swarm/app/json.hpp"
#include "swarm/app/process.hpp"

namespace swarm::gs {
namespace {

using nlohmann::json;
namespace topics = comms::topics;

// A sample as the run loop takes it: its record and, for the topics the model follows, the value.
template <typename Topic>
Incoming Heard(const typename Topic::Core& v, const comms::SampleMeta& m) {
  Incoming in;
  in.topic = Topic::kName;
  in.t_s = app::MonotonicNowS();
  in.writer = m.writer;
  in.sample = app::ToJson(v);
  if constexpr (std::is_same_v<Topic, topics::Coverage>) in.coverage = v;
  if constexpr (std::is_same_v<Topic, topics::State>) in.state = v;
  if constexpr (std::is_same_v<Topic, topics::Election>) in.election = v;
  if constexpr (std::is_same_v<Topic, topics::DetectionTopic>) in.detection = v;
  if constexpr (std::is_same_v<Topic, topics::Rescue>) in.rescue = v;
  if constexpr (std::is_same_v<Topic, topics::EventTopic>) in.event = v;
  if constexpr (std::is_same_v<Topic, topics::CommandAckTopic>) in.command_ack = v;
  return in;
}

template <typename Topic>
void Count(json& out, const std::unique_ptr<comms::Reader<Topic>>& r) {
  if (!r) return;
  const comms::ReaderCounters c = r->counters();
  out[Topic::kName] = {{"accepted", c.accepted},
                       {"rejected", c.rejected},
                       {"lost_by_transport", c.lost_by_transport},
                       {"deadline_missed", c.deadline_missed},
                       {"writers_lost", c.writers_lost},
                       {"undecodable", c.undecodable}};
}

}  // namespace

bool Listeners::Start(std::string* error) {
  return Add<topics::State>(&state_, error) && Add<topics::Election>(&election_, error) &&
         Add<topics::AllocationTopic>(&allocation_, error) &&
         Add<topics::Coverage>(&coverage_, error) &&
         Add<topics::DetectionTopic>(&detection_, error) &&
         Add<topics::DetectionAckTopic>(&detection_ack_, error) &&
         Add<topics::Rescue>(&rescue_, error) &&
         Add<topics::CommandAckTopic>(&command_ack_, error) &&
         Add<topics::EventTopic>(&event_, error);
}

void Listeners::PollSilence() {
  if (state_) state_->PollSilence();
}

int Listeners::DetectionWriters() const { return detection_ ? detection_->matched_writers() : 0; }

json Listeners::Counters() const {
  json out = json::object();
  Count(out, state_);
  Count(out, election_);
  Count(out, allocation_);
  Count(out, coverage_);
  Count(out, detection_);
  Count(out, detection_ack_);
  Count(out, rescue_);
  Count(out, command_ack_);
  Count(out, event_);
  return out;
}

template <typename Topic>
bool Listeners::Add(std::unique_ptr<comms::Reader<Topic>>* reader, std::string* error) {
  typename comms::Reader<Topic>::Callbacks cb;
  cb.on_sample = [this](const typename Topic::Core& v, const comms::SampleMeta& m) {
    inbox_->Push(Heard<Topic>(v, m));
  };
  cb.on_writer_lost = [this](const comms::WriterKey& w) {
    Incoming in;
    in.topic = Topic::kName;
    in.t_s = app::MonotonicNowS();
    in.writer_lost = true;
    in.writer = w;
    inbox_->Push(std::move(in));
  };
  cb.on_rejected = [this](const std::string& why, const comms::SampleMeta& m) {
    Incoming in;
    in.topic = Topic::kName;
    in.t_s = app::MonotonicNowS();
    in.rejected = true;
    in.sample = why;
    in.writer = m.writer;
    inbox_->Push(std::move(in));
  };
  *reader = comms::Reader<Topic>::Create(node_, std::move(cb), error);
  return *reader != nullptr;
}

}  // namespace swarm::gs
