// Typed writers and readers of core types over the swarm topics.
//
// A Reader converts every sample with FromIdl; samples that fail validation are dropped and
// counted, never delivered. Callbacks run on a Fast DDS listener thread: keep them short (push
// into a queue) and thread-safe.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "swarm/comms/convert.hpp"
#include "swarm/comms/node.hpp"
#include "swarm/comms/silence_watch.hpp"
#include "swarm/comms/static_discovery.hpp"
#include "swarm/comms/topics.hpp"

namespace swarm::comms {

std::string ToString(const WriterKey& key);

struct SampleMeta {
  WriterKey writer{};
  std::int64_t source_timestamp_ns = 0;  ///< the writer's wall clock at write
};

/// What a reader has seen since it was made.
struct ReaderCounters {
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;           ///< failed validation
  std::uint64_t undecodable = 0;        ///< not even CDR (this topic's type, whole process)
  std::uint64_t lost_by_transport = 0;  ///< samples the middleware reports lost
  std::uint64_t deadline_missed = 0;    ///< state topic: deadlines passed without a sample
  std::uint64_t writers_lost = 0;       ///< state topic: writers silent for the lease
  std::string last_rejection;
};

/// The generated type support, hardened: Fast CDR throws on some malformed payloads (a bad
/// encapsulation header, for one) where the generated code catches only a short buffer, and an
/// exception out of deserialize() would end the process in the middleware's thread. Here any
/// CDR error is a sample that cannot be decoded: dropped, and counted per type.
template <typename PubSub>
class Guarded : public PubSub {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSub::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      undecodable_.fetch_add(1, std::memory_order_relaxed);
      return false;
    } catch (const std::exception&) {  // e.g. an allocation a hostile length asks for
      undecodable_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
  }
  /// Samples of this type, in this process, that could not be decoded.
  static std::uint64_t undecodable() { return undecodable_.load(std::memory_order_relaxed); }

 private:
  static inline std::atomic<std::uint64_t> undecodable_{0};
};

/// Under static discovery, gives an endpoint of Topic the user id its peers know it by (see
/// static_discovery.hpp); false with *error for a topic not in topics::All.
template <typename Topic, typename Qos>
bool NumberForStaticDiscovery(const Node& node, bool reader, Qos* qos, std::string* error) {
  if (!node.config().static_discovery) return true;
  if (topics::kIndex<Topic> < 0) {
    if (error) *error = std::string("static discovery knows no topic ") + Topic::kName;
    return false;
  }
  qos->endpoint().user_defined_id = static_cast<std::int16_t>(
      StaticUserId(node.config().participant_id, topics::kIndex<Topic>, reader));
  return true;
}

template <typename Topic>
class Writer {
 public:
  using Core = typename Topic::Core;

  /// @returns nullptr with *error set on failure.
  static std::unique_ptr<Writer> Create(Node* node, std::string* error) {
    eprosima::fastdds::dds::Topic* topic = node->GetTopic(
        Topic::kName, eprosima::fastdds::dds::TypeSupport(new Guarded<typename Topic::PubSub>()),
        error);
    if (topic == nullptr) return nullptr;
    auto qos = WriterQos(Topic::kQos, node->config().timing);
    if (!NumberForStaticDiscovery<Topic>(*node, false, &qos, error)) return nullptr;
    auto* w = node->publisher()->create_datawriter(topic, qos, nullptr);
    if (w == nullptr) {
      if (error) *error = std::string("cannot create a writer on ") + Topic::kName;
      return nullptr;
    }
    return std::unique_ptr<Writer>(new Writer(node, w));
  }
  ~Writer() { node_->publisher()->delete_datawriter(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Publishes one sample. False if the middleware refused it (counted in failures()).
  bool Write(const Core& value) {
    typename Topic::Idl sample = ToIdl(value);
    if (writer_->write(&sample)) return true;
    failures_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  /// Publishes an IDL sample as is: for tools and tests that must send what validation rejects.
  bool WriteRaw(typename Topic::Idl* sample) { return writer_->write(sample); }

  std::uint64_t failures() const { return failures_.load(std::memory_order_relaxed); }
  eprosima::fastdds::dds::DataWriter* raw() { return writer_; }

 private:
  Writer(Node* node, eprosima::fastdds::dds::DataWriter* writer) : node_(node), writer_(writer) {}
  Node* node_;
  eprosima::fastdds::dds::DataWriter* writer_;
  std::atomic<std::uint64_t> failures_{0};
};

/// The agent a sample speaks for, which under DDS-Security must be the identity its writer
/// authenticated with: its state, coverage, election messages, events and command answers, and
/// the allocations it issues. Detections may be relayed and rescue tasks are written by the
/// leader and the rescuer, so they claim no writer.
inline std::optional<types::AgentId> ClaimedAgent(const types::AgentState& s) { return s.agent_id; }
inline std::optional<types::AgentId> ClaimedAgent(const types::CoverageState& c) {
  return c.agent_id;
}
inline std::optional<types::AgentId> ClaimedAgent(const types::ElectionMessage& m) {
  return m.sender_id;
}
inline std::optional<types::AgentId> ClaimedAgent(const types::Event& e) { return e.source_id; }
inline std::optional<types::AgentId> ClaimedAgent(const types::CommandAck& a) { return a.agent_id; }
inline std::optional<types::AgentId> ClaimedAgent(const types::Allocation& a) {
  return a.issuer_id;
}
template <typename T>
std::optional<types::AgentId> ClaimedAgent(const T&) {
  return std::nullopt;
}

template <typename Topic>
class Reader : private eprosima::fastdds::dds::DataReaderListener {
 public:
  using Core = typename Topic::Core;
  using OnSample = std::function<void(const Core&, const SampleMeta&)>;
  using OnWriterLost = std::function<void(const WriterKey&)>;
  using OnRejected = std::function<void(const std::string& why, const SampleMeta&)>;

  struct Callbacks {
    OnSample on_sample;
    OnWriterLost on_writer_lost;  ///< state topic: silent for the lease (from PollSilence)
    OnRejected on_rejected;
  };

  /// `addressed_to` (election topic only): the reader of that agent gets no answers addressed
  /// to other candidates, and their writers do not send them (Node::AddressedTopic).
  static std::unique_ptr<Reader> Create(Node* node,
                                        Callbacks callbacks,
                                        std::string* error,
                                        types::AgentId addressed_to = types::kNoAgent) {
    eprosima::fastdds::dds::Topic* topic = node->GetTopic(
        Topic::kName, eprosima::fastdds::dds::TypeSupport(new Guarded<typename Topic::PubSub>()),
        error);
    if (topic == nullptr) return nullptr;
    eprosima::fastdds::dds::TopicDescription* description = topic;
    if (addressed_to != types::kNoAgent) {
      if (!std::is_same_v<typename Topic::Core, types::ElectionMessage>) {
        if (error)
          *error =
              std::string("only the election topic is filtered by address, not ") + Topic::kName;
        return nullptr;
      }
      description = node->AddressedTopic(topic, addressed_to, error);
      if (description == nullptr) return nullptr;
    }
    std::unique_ptr<Reader> r(new Reader(node, std::move(callbacks)));
    if constexpr (Topic::kQos == QosClass::kState) {
      r->silence_.emplace(node->config().timing.state_deadline_s(),
                          node->config().timing.state_lease_s());
    }
    auto qos = ReaderQos(Topic::kQos, node->config().timing);
    if (!NumberForStaticDiscovery<Topic>(*node, true, &qos, error)) return nullptr;
    r->reader_ = node->subscriber()->create_datareader(description, qos, r.get(),
                                                       eprosima::fastdds::dds::StatusMask::all());
    if (r->reader_ == nullptr) {
      if (error) *error = std::string("cannot create a reader on ") + Topic::kName;
      return nullptr;
    }
    return r;
  }
  ~Reader() override {
    if (reader_ != nullptr) {
      reader_->set_listener(nullptr);
      node_->subscriber()->delete_datareader(reader_);
    }
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  ReaderCounters counters() const {
    std::lock_guard<std::mutex> lock(mutex_);
    ReaderCounters c = counters_;
    c.accepted = accepted_.load(std::memory_order_relaxed);
    c.undecodable = Guarded<typename Topic::PubSub>::undecodable();
    if (silence_) c.deadline_missed = silence_->deadlines_missed();
    return c;
  }

  /// State topic: reports each writer silent for the lease (3 periods) to on_writer_lost, in
  /// the calling thread, once per silence, and counts the deadlines (2 periods) that passed
  /// without a sample. Call it often (every loop iteration): it is the failure detector the
  /// DDS liveliness and deadline QoS would be, without a middleware timer per sample.
  void PollSilence() {
    if (!silence_) return;
    std::vector<WriterKey> lost;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      lost = silence_->Lost(Now());
      counters_.writers_lost += lost.size();
    }
    if (callbacks_.on_writer_lost) {
      for (const WriterKey& w : lost) callbacks_.on_writer_lost(w);
    }
  }

  /// Writers this reader is matched with now.
  int matched_writers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

 private:
  Reader(Node* node, Callbacks callbacks) : node_(node), callbacks_(std::move(callbacks)) {}

  static double Now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }

  // Under DDS-Security, a sample that speaks for an agent comes from that agent's identity.
  bool Authentic(const Core& value, const WriterKey& writer, std::string* why) const {
    if (!node_->secured()) return true;
    const std::optional<types::AgentId> claimed = ClaimedAgent(value);
    if (!claimed || *claimed == types::kNoAgent) return true;
    const std::string identity = node_->AuthenticatedIdentity(writer);
    if (identity == "agent" + std::to_string(*claimed)) return true;
    *why = "speaks for agent " + std::to_string(*claimed) + " but its writer authenticated as " +
           (identity.empty() ? std::string("nobody known") : "'" + identity + "'");
    return false;
  }

  static WriterKey KeyOf(const eprosima::fastdds::dds::InstanceHandle_t& h) {
    WriterKey k{};
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = h.value[i];
    return k;
  }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    typename Topic::Idl sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      SampleMeta meta;
      meta.writer = KeyOf(info.publication_handle);
      meta.source_timestamp_ns = info.source_timestamp.to_ns();
      Core value;
      std::string why;
      if (FromIdl(sample, &value, &why) && Authentic(value, meta.writer, &why)) {
        accepted_.fetch_add(1, std::memory_order_relaxed);
        if (silence_) {
          std::lock_guard<std::mutex> lock(mutex_);
          silence_->Heard(meta.writer, Now());
        }
        if (callbacks_.on_sample) callbacks_.on_sample(value, meta);
      } else {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          ++counters_.rejected;
          counters_.last_rejection = why;
        }
        if (callbacks_.on_rejected) callbacks_.on_rejected(why, meta);
      }
    }
  }

  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus& status) override {
    std::lock_guard<std::mutex> lock(mutex_);
    counters_.lost_by_transport += static_cast<std::uint64_t>(status.total_count_change);
  }

  Node* node_;
  Callbacks callbacks_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::atomic<std::uint64_t> accepted_{0};  // no lock per sample (but the state silence watch)
  mutable std::mutex mutex_;
  ReaderCounters counters_;
  std::optional<SilenceWatch> silence_;  // state topic only; guarded by mutex_
};

}  // namespace swarm::comms
