// swarm_bench_latency: AgentState round-trip latency between two processes, through our comms
// layer (typed Writer/Reader with conversion and validation) and through raw Fast DDS
// (DataWriter/DataReader on the IDL type), over the same participant settings and QoS.
//
//   swarm_bench_latency --layer comms --transport udp --samples 10000
//
// The ping side forks the pong side (the same program with --role pong).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <mutex>

#include <CLI/CLI.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <nlohmann/json.hpp>

#include "swarm/app/process.hpp"
#include "swarm/comms/pubsub.hpp"

namespace {

namespace app = swarm::app;
namespace comms = swarm::comms;
namespace dds = eprosima::fastdds::dds;

// Two topics with the state type and the state QoS: ping and pong.
struct PingTopic : comms::topics::State {
  static constexpr const char* kName = "bench/ping";
};
struct PongTopic : comms::topics::State {
  static constexpr const char* kName = "bench/pong";
};

struct Options {
  std::string role = "ping";
  std::string layer = "comms";
  std::string transport = "udp";
  int domain = 150;
  int samples = 10000;
  int warmup = 500;
};

using Clock = std::chrono::steady_clock;

// Wakes the ping loop when the pong of the expected sequence number arrives.
struct Waiter {
  std::mutex mutex;
  std::condition_variable cv;
  uint32_t last = 0;
  void Got(uint32_t seq) {
    std::lock_guard<std::mutex> lock(mutex);
    last = seq;
    cv.notify_one();
  }
  bool Wait(uint32_t seq, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex);
    return cv.wait_for(lock, timeout, [&] { return last == seq; });
  }
};

// The raw path: the IDL type straight through DataWriter/DataReader.
class RawEndpoint : public dds::DataReaderListener {
 public:
  RawEndpoint(comms::Node* node, const char* out_topic, const char* in_topic, bool echo)
      : node_(node), echo_(echo) {
    std::string error;
    dds::Topic* out =
        node->GetTopic(out_topic, dds::TypeSupport(new swarm::msg::AgentStatePubSubType()), &error);
    dds::Topic* in =
        node->GetTopic(in_topic, dds::TypeSupport(new swarm::msg::AgentStatePubSubType()), &error);
    const auto& timing = node->config().timing;
    writer_ = node->publisher()->create_datawriter(
        out, comms::WriterQos(comms::QosClass::kState, timing), nullptr);
    reader_ = node->subscriber()->create_datareader(
        in, comms::ReaderQos(comms::QosClass::kState, timing), this);
  }
  ~RawEndpoint() override {
    reader_->set_listener(nullptr);
    node_->subscriber()->delete_datareader(reader_);
    node_->publisher()->delete_datawriter(writer_);
  }
  bool Write(swarm::msg::AgentState* s) { return writer_->write(s); }
  Waiter waiter;

 private:
  void on_data_available(dds::DataReader* reader) override {
    swarm::msg::AgentState s;
    dds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (echo_) {
        writer_->write(&s);
      } else {
        waiter.Got(s.seq());
      }
    }
  }
  comms::Node* node_;
  bool echo_;
  dds::DataWriter* writer_ = nullptr;
  dds::DataReader* reader_ = nullptr;
};

std::unique_ptr<comms::Node> MakeNode(const Options& o, int participant_id) {
  comms::NodeConfig c;
  c.name = "bench_" + o.role;
  c.domain_id = o.domain;
  c.participant_id = participant_id;
  c.max_agent_id = 1;
  c.timing.state_period_s = 0.1;
  if (!comms::ParseTransport(o.transport, &c.transport)) return nullptr;
  std::string error;
  auto node = comms::Node::Create(c, &error);
  if (!node) std::cerr << error << "\n";
  return node;
}

swarm::types::AgentState Sample(uint32_t seq) {
  swarm::types::AgentState s;
  s.agent_id = 1;
  s.incarnation = 1;
  s.seq = seq;
  s.p_W = {100, 200, 50};
  return s;
}

int RunPong(const Options& o) {
  auto node = MakeNode(o, comms::kFirstToolParticipant + 1);
  if (!node) return app::kExitFailure;
  std::string error;
  if (o.layer == "raw") {
    RawEndpoint ep(node.get(), PongTopic::kName, PingTopic::kName, true);
    while (!app::StopRequested()) app::SleepUntil(app::MonotonicNowS() + 0.1);
    return app::kExitOk;
  }
  auto writer = comms::Writer<PongTopic>::Create(node.get(), &error);
  comms::Reader<PingTopic>::Callbacks cb;
  cb.on_sample = [&](const swarm::types::AgentState& s, const comms::SampleMeta&) {
    writer->Write(s);
  };
  auto reader = comms::Reader<PingTopic>::Create(node.get(), cb, &error);
  while (!app::StopRequested()) app::SleepUntil(app::MonotonicNowS() + 0.1);
  reader.reset();
  writer.reset();
  return app::kExitOk;
}

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  return v[i];
}

int RunPing(const Options& o, const char* self) {
  const pid_t pong = fork();
  if (pong == 0) {
    execl(self, self, "--role", "pong", "--layer", o.layer.c_str(), "--transport",
          o.transport.c_str(), "--domain", std::to_string(o.domain).c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  auto node = MakeNode(o, comms::kFirstToolParticipant);
  if (!node) return app::kExitFailure;
  std::string error;
  std::unique_ptr<RawEndpoint> raw;
  std::unique_ptr<comms::Writer<PingTopic>> writer;
  std::unique_ptr<comms::Reader<PongTopic>> reader;
  Waiter comms_waiter;
  Waiter* waiter = &comms_waiter;
  if (o.layer == "raw") {
    raw = std::make_unique<RawEndpoint>(node.get(), PingTopic::kName, PongTopic::kName, false);
    waiter = &raw->waiter;
  } else {
    writer = comms::Writer<PingTopic>::Create(node.get(), &error);
    comms::Reader<PongTopic>::Callbacks cb;
    cb.on_sample = [&](const swarm::types::AgentState& s, const comms::SampleMeta&) {
      comms_waiter.Got(s.seq);
    };
    reader = comms::Reader<PongTopic>::Create(node.get(), cb, &error);
  }
  auto send = [&](uint32_t seq) {
    if (raw) {
      swarm::msg::AgentState m = comms::ToIdl(Sample(seq));
      return raw->Write(&m);
    }
    return writer->Write(Sample(seq));
  };

  // Wait until the pong side answers (discovery), then warm up, then measure.
  uint32_t seq = 0;
  const double give_up = app::MonotonicNowS() + 20.0;
  while (true) {
    send(++seq);
    if (waiter->Wait(seq, std::chrono::milliseconds(50))) break;
    if (app::MonotonicNowS() > give_up || app::StopRequested()) {
      std::cerr << "no answer from the pong process within 20 s\n";
      kill(pong, SIGTERM);
      waitpid(pong, nullptr, 0);
      return app::kExitFailure;
    }
  }
  std::vector<double> rtt_us;
  rtt_us.reserve(static_cast<std::size_t>(o.samples));
  int lost = 0;
  for (int i = 0; i < o.warmup + o.samples && !app::StopRequested(); ++i) {
    const auto t0 = Clock::now();
    send(++seq);
    if (!waiter->Wait(seq, std::chrono::milliseconds(100))) {
      ++lost;
      continue;
    }
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    if (i >= o.warmup) rtt_us.push_back(us);
  }
  reader.reset();
  writer.reset();
  raw.reset();
  kill(pong, SIGTERM);
  waitpid(pong, nullptr, 0);
  if (rtt_us.empty()) return app::kExitFailure;
  const nlohmann::json result = {{"layer", o.layer},
                                 {"transport", o.transport},
                                 {"samples", rtt_us.size()},
                                 {"lost", lost},
                                 {"rtt_p50_us", Percentile(rtt_us, 0.50)},
                                 {"rtt_p90_us", Percentile(rtt_us, 0.90)},
                                 {"rtt_p99_us", Percentile(rtt_us, 0.99)},
                                 {"rtt_max_us", Percentile(rtt_us, 1.0)}};
  std::cout << result.dump() << std::endl;
  return app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  app::InstallStopSignals();
  CLI::App cli{"AgentState round-trip latency between two processes"};
  Options o;
  cli.add_option("--role", o.role, "ping (measures; starts pong) or pong")
      ->check(CLI::IsMember({"ping", "pong"}));
  cli.add_option("--layer", o.layer, "comms: our typed layer; raw: Fast DDS directly")
      ->check(CLI::IsMember({"comms", "raw"}));
  cli.add_option("--transport", o.transport, "udp (127.0.0.1) or shm")
      ->check(CLI::IsMember({"udp", "shm"}));
  cli.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 200));
  cli.add_option("--samples", o.samples, "measured round trips")->check(CLI::Range(10, 10000000));
  cli.add_option("--warmup", o.warmup, "unmeasured round trips first")
      ->check(CLI::Range(0, 100000));
  if (const auto rc = app::ParseCommandLine(&cli, argc, argv)) return *rc;
  return o.role == "pong" ? RunPong(o) : RunPing(o, "/proc/self/exe");
}
