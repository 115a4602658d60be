// Two participants in one process over the real transports: samples arrive, hostile samples
// are rejected and counted, and nothing is announced beyond loopback.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <set>
#include <thread>
#include <tuple>

#include <gtest/gtest.h>

#include <fastdds/dds/core/StackAllocatedSequence.hpp>

#include "support/fixtures.hpp"
#include "support/test_domain.hpp"
#include "swarm/comms/addressed_filter.hpp"
#include "swarm/comms/pubsub.hpp"
#include "swarm/comms/static_discovery.hpp"

namespace swarm::comms {
namespace {

using namespace std::chrono_literals;

NodeConfig Config(int participant_id, Transport transport) {
  NodeConfig c;
  c.name = "test_" + std::to_string(participant_id);
  c.domain_id = swarm::testing::PrivateDomain();
  c.participant_id = participant_id;
  c.transport = transport;
  c.max_agent_id = 4;
  return c;
}

// Collects delivered samples and rejections from a reader of Topic.
template <typename Topic>
struct SinkOf {
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<typename Topic::Core> samples;
  std::vector<std::string> rejections;

  typename Reader<Topic>::Callbacks Callbacks() {
    typename Reader<Topic>::Callbacks cb;
    cb.on_sample = [this](const typename Topic::Core& s, const SampleMeta&) {
      std::lock_guard<std::mutex> lock(mutex);
      samples.push_back(s);
      cv.notify_all();
    };
    cb.on_rejected = [this](const std::string& why, const SampleMeta&) {
      std::lock_guard<std::mutex> lock(mutex);
      rejections.push_back(why);
      cv.notify_all();
    };
    return cb;
  }
  template <typename Pred>
  bool WaitFor(Pred pred, std::chrono::milliseconds timeout = 5000ms) {
    std::unique_lock<std::mutex> lock(mutex);
    return cv.wait_for(lock, timeout, pred);
  }
};
using Sink = SinkOf<topics::State>;

types::AgentState State(uint32_t seq) {
  return testing::StateOf(1).Incarnation(5).Seq(seq).At({1, 2, 3});
}

class CommsTest : public ::testing::TestWithParam<Transport> {};

TEST_P(CommsTest, SamplesFlowAndHostileOnesAreCounted) {
  std::string error;
  auto a = Node::Create(Config(kFirstToolParticipant, GetParam()), &error);
  auto b = Node::Create(Config(kFirstToolParticipant + 1, GetParam()), &error);
  ASSERT_TRUE(a && b) << error;
  Sink sink;
  auto writer = Writer<topics::State>::Create(a.get(), &error);
  auto reader = Reader<topics::State>::Create(b.get(), sink.Callbacks(), &error);
  ASSERT_TRUE(writer && reader) << error;

  // When the writer publishes until the reader has matched and received a sample
  uint32_t seq = 0;
  bool got = false;
  for (int i = 0; i < 100 && !got; ++i) {
    ASSERT_TRUE(writer->Write(State(++seq)));
    got = sink.WaitFor([&] { return !sink.samples.empty(); }, 50ms);
  }
  ASSERT_TRUE(got) << "no sample within 5 s";
  EXPECT_EQ(sink.samples.back().p_W, Eigen::Vector3d(1, 2, 3));

  // Then a sample with an out-of-range enum is rejected, counted, and not delivered.
  const size_t delivered = sink.samples.size();
  msg::AgentState hostile = ToIdl(State(++seq));
  hostile.flight_mode(static_cast<msg::Mode>(1000));
  ASSERT_TRUE(writer->WriteRaw(&hostile));
  ASSERT_TRUE(sink.WaitFor([&] { return !sink.rejections.empty(); }));
  EXPECT_EQ(sink.rejections[0], "flight_mode out of range");
  EXPECT_EQ(sink.samples.size(), delivered);
  const ReaderCounters c = reader->counters();
  EXPECT_EQ(c.rejected, 1u);
  EXPECT_EQ(c.last_rejection, "flight_mode out of range");
  EXPECT_EQ(c.accepted, delivered);
  reader.reset();
  writer.reset();
}

// Fast DDS 2.9 frees a reader's instance only once every writer of it is gone, so a writer that
// stays connected and makes up keys would fill the reader for good. Samples under 5000 fresh
// detection ids (more than the 4096 instances detections once had), then under 300 agent ids
// no scenario has (more than the 256 instances every reader once had): the genuine sample after
// them still arrives.
TEST_P(CommsTest, AWriterMakingUpKeysCannotFillAReader) {
  std::string error;
  auto a = Node::Create(Config(kFirstToolParticipant + 8, GetParam()), &error);
  auto b = Node::Create(Config(kFirstToolParticipant + 9, GetParam()), &error);
  ASSERT_TRUE(a && b) << error;
  SinkOf<topics::DetectionTopic> reports;
  auto dw = Writer<topics::DetectionTopic>::Create(a.get(), &error);
  auto dr = Reader<topics::DetectionTopic>::Create(b.get(), reports.Callbacks(), &error);
  Sink states;
  auto sw = Writer<topics::State>::Create(a.get(), &error);
  auto sr = Reader<topics::State>::Create(b.get(), states.Callbacks(), &error);
  ASSERT_TRUE(dw && dr && sw && sr) << error;
  types::Detection d;
  d.reporter_id = 1;
  d.p_W = {5, 5, 0};
  d.confidence = 0.9;
  d.looks = 2;
  // Given matched endpoints
  bool matched = false;
  for (int i = 0; i < 100 && !matched; ++i) {
    d.detection_id = types::MakeDetectionId(1, 1, 1);
    dw->Write(d);
    sw->Write(State(1));
    matched = reports.WaitFor([&] { return !reports.samples.empty(); }, 50ms) &&
              states.WaitFor([&] { return !states.samples.empty(); }, 50ms);
  }
  ASSERT_TRUE(matched) << (reports.rejections.empty() ? std::string("no rejection")
                                                      : reports.rejections.front())
                       << " / " << (states.rejections.empty() ? "" : states.rejections.front());
  // When a writer floods them with keys (invalid ones: reporter 0 owns no id)
  for (std::uint32_t k = 0; k < 5000; ++k) {
    msg::Detection bad = ToIdl(d);
    bad.detection_id(types::MakeDetectionId(2, 9, k));
    ASSERT_TRUE(dw->WriteRaw(&bad));
  }
  for (std::uint16_t id = 1000; id < 1300; ++id) {
    types::AgentState s = State(2);
    s.agent_id = id;
    ASSERT_TRUE(sw->Write(s));
  }
  // Then a genuine report and a genuine state still arrive
  d.detection_id = types::MakeDetectionId(1, 1, 2);
  const auto genuine_report = d.detection_id;
  bool report_arrived = false, state_arrived = false;
  for (int i = 0; i < 200 && !(report_arrived && state_arrived); ++i) {
    dw->Write(d);
    sw->Write(State(3));
    report_arrived = reports.WaitFor(
        [&] {
          return std::any_of(reports.samples.begin(), reports.samples.end(),
                             [&](const auto& r) { return r.detection_id == genuine_report; });
        },
        50ms);
    state_arrived = states.WaitFor(
        [&] {
          return std::any_of(states.samples.begin(), states.samples.end(),
                             [](const auto& st) { return st.agent_id == 1 && st.seq == 3; });
        },
        50ms);
  }
  EXPECT_TRUE(report_arrived) << "the genuine report was shut out";
  EXPECT_TRUE(state_arrived) << "the genuine state was shut out";
  EXPECT_GE(reports.rejections.size(), 1u) << "the invalid reports were refused";
}

TEST_P(CommsTest, AStateWriterFallenSilentIsReportedLostOnceAfterTheLease) {
  std::string error;
  auto a = Node::Create(Config(kFirstToolParticipant + 4, GetParam()), &error);
  auto b = Node::Create(Config(kFirstToolParticipant + 5, GetParam()), &error);
  ASSERT_TRUE(a && b) << error;
  Sink sink;
  std::vector<WriterKey> lost;
  auto cb = sink.Callbacks();
  cb.on_writer_lost = [&](const WriterKey& w) { lost.push_back(w); };
  auto writer = Writer<topics::State>::Create(a.get(), &error);
  auto reader = Reader<topics::State>::Create(b.get(), cb, &error);
  ASSERT_TRUE(writer && reader) << error;
  const double lease_s = b->config().timing.state_lease_s();

  // While the writer speaks every half period, it is never lost.
  uint32_t seq = 0;
  const auto period = std::chrono::duration<double>(b->config().timing.state_period_s / 2);
  auto silent_at = std::chrono::steady_clock::now();
  for (int i = 0; i < 40; ++i) {
    writer->Write(State(++seq));
    silent_at = std::chrono::steady_clock::now();  // the silence counts from the last write
    std::this_thread::sleep_for(period);
    reader->PollSilence();
  }
  ASSERT_FALSE(sink.samples.empty());
  EXPECT_TRUE(lost.empty()) << "lost while writing";

  // When it falls silent (alive, matched, writing nothing), it is lost after the lease, once.
  // (Measured from the last write, not from here: on a busy machine the last sleep can
  // outlast half the lease.)
  std::chrono::duration<double> lost_after{0};
  for (int i = 0; i < 300 && lost.empty(); ++i) {
    std::this_thread::sleep_for(10ms);
    reader->PollSilence();
    lost_after = std::chrono::steady_clock::now() - silent_at;
  }
  ASSERT_EQ(lost.size(), 1u) << "not reported lost within 3 s";
  EXPECT_GE(lost_after.count(), lease_s - period.count() - 0.01) << "lost before the lease";
  for (int i = 0; i < 30; ++i) {
    std::this_thread::sleep_for(10ms);
    reader->PollSilence();
  }
  EXPECT_EQ(lost.size(), 1u) << "one silence, one report";
  const ReaderCounters c = reader->counters();
  EXPECT_EQ(c.writers_lost, 1u);
  EXPECT_GE(c.deadline_missed, 1u) << "the deadline passed before the lease did";

  // Heard again, it is watched again.
  writer->Write(State(++seq));
  ASSERT_TRUE(sink.WaitFor([&] { return sink.samples.back().seq == seq; }));
  reader->PollSilence();
  EXPECT_EQ(lost.size(), 1u);
}

TEST_P(CommsTest, AnnouncedLocatorsStayOnThisHost) {
  std::string error;
  auto a = Node::Create(Config(kFirstToolParticipant + 2, GetParam()), &error);
  auto b = Node::Create(Config(kFirstToolParticipant + 3, GetParam()), &error);
  ASSERT_TRUE(a && b) << error;
  std::map<std::string, std::vector<std::string>> seen;
  for (int i = 0; i < 100; ++i) {
    seen = b->DiscoveredLocators();
    if (seen.count(a->config().name)) break;
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_EQ(seen.count(a->config().name), 1u) << "participant not discovered";
  const auto& locs = seen[a->config().name];
  ASSERT_FALSE(locs.empty());
  for (const auto& l : locs) {
    if (GetParam() == Transport::kShm) {
      EXPECT_EQ(l.rfind("SHM:", 0), 0u) << l;
    } else {
      EXPECT_EQ(l.rfind("UDPv4:127.0.0.1:", 0), 0u) << l;
    }
  }
  if (GetParam() == Transport::kUdpLoopback) {
    // Exactly the well-known unicast ports of its participant id: no multicast locator.
    const int d = a->config().domain_id;
    const int p = a->config().participant_id;
    EXPECT_EQ(locs, (std::vector<std::string>{
                        "UDPv4:127.0.0.1:" + std::to_string(7400 + 250 * d + 10 + 2 * p),
                        "UDPv4:127.0.0.1:" + std::to_string(7400 + 250 * d + 11 + 2 * p)}));
  }
}

INSTANTIATE_TEST_SUITE_P(Transports,
                         CommsTest,
                         ::testing::Values(Transport::kUdpLoopback, Transport::kShm),
                         [](const auto& param_info) {
                           return std::string(ToString(param_info.param));
                         });

// A Fast DDS discovery server on loopback (fast-discovery-server from fastdds-tools).
class DiscoveryServer {
 public:
  DiscoveryServer(int id, std::uint16_t port) {
    pid_ = fork();
    if (pid_ == 0) {
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, 1);
      dup2(null, 2);
      const std::string i = std::to_string(id), p = std::to_string(port);
      execlp("fast-discovery-server", "fast-discovery-server", "-i", i.c_str(), "-l", "127.0.0.1",
             "-p", p.c_str(), nullptr);
      _exit(127);
    }
  }
  ~DiscoveryServer() { Stop(); }
  void Stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

bool HaveDiscoveryServer() {
  return std::system("command -v fast-discovery-server >/dev/null") == 0;
}

// Writes states from `from` until `to`'s sink has one, or `tries` x 50 ms pass.
bool Reaches(Node* from, Sink* to, uint32_t tries = 200) {
  std::string error;
  auto w = Writer<topics::State>::Create(from, &error);
  if (!w) return false;
  for (uint32_t seq = 1; seq <= tries; ++seq) {
    w->Write(State(seq));
    if (to->WaitFor([&] { return !to->samples.empty(); }, 50ms)) return true;
  }
  return false;
}

TEST(DiscoveryServerTest, ClientsMatchThroughThePrimaryAndThenTheBackup) {
  if (!HaveDiscoveryServer()) GTEST_SKIP() << "fast-discovery-server not installed (fastdds-tools)";
  const auto port = static_cast<std::uint16_t>(11811 + 2 * swarm::testing::PrivateDomain());
  const std::string primary = "127.0.0.1:" + std::to_string(port);
  const std::string backup = "127.0.0.1:" + std::to_string(port + 1);
  auto client = [&](int id) {
    NodeConfig c = Config(id, Transport::kUdpLoopback);
    c.discovery_servers = {primary, backup};
    return c;
  };
  std::string error;
  auto a = Node::Create(client(kFirstToolParticipant + 4), &error);
  auto b = Node::Create(client(kFirstToolParticipant + 5), &error);
  ASSERT_TRUE(a && b) << error;
  Sink at_b;
  auto reader_b = Reader<topics::State>::Create(b.get(), at_b.Callbacks(), &error);
  ASSERT_TRUE(reader_b) << error;
  // Clients announce to the servers only: with none up, they never meet.
  EXPECT_FALSE(Reaches(a.get(), &at_b, 30)) << "clients met without a discovery server";
  DiscoveryServer server0(0, port), server1(1, static_cast<std::uint16_t>(port + 1));
  EXPECT_TRUE(Reaches(a.get(), &at_b)) << "two clients of the same servers never matched";

  // The primary goes; a client that joins now is discovered through the backup.
  server0.Stop();
  auto c = Node::Create(client(kFirstToolParticipant + 6), &error);
  ASSERT_TRUE(c) << error;
  Sink at_c;
  auto reader_c = Reader<topics::State>::Create(c.get(), at_c.Callbacks(), &error);
  ASSERT_TRUE(reader_c) << error;
  EXPECT_TRUE(Reaches(a.get(), &at_c)) << "a late client never matched through the backup";
}

// Election messages seen by one reader, in order.
struct ElectionSink : SinkOf<topics::Election> {
  bool WaitForTerm(std::uint32_t term, std::chrono::milliseconds timeout) {
    return WaitFor(
        [&] {
          return std::any_of(samples.begin(), samples.end(),
                             [&](const auto& m) { return m.term == term; });
        },
        timeout);
  }
};

// Under simple discovery the writer filters for each addressed reader; under static discovery
// it knows no reader's filter, and each reader filters what it receives.
class AddressedElectionReader : public ::testing::TestWithParam<bool> {};

TEST_P(AddressedElectionReader, AnswersReachTheirCandidateAloneEverythingElseEveryone) {
  std::string error;
  auto config = [](int id) {
    NodeConfig c = Config(id, Transport::kUdpLoopback);
    c.static_discovery = GetParam();
    return c;
  };
  auto w = Node::Create(config(kFirstToolParticipant + 7), &error);
  auto two = Node::Create(config(kFirstToolParticipant + 8), &error);
  auto three = Node::Create(config(kFirstToolParticipant + 9), &error);
  ASSERT_TRUE(w && two && three) << error;
  ElectionSink at2, at3, observer;
  auto writer = Writer<topics::Election>::Create(w.get(), &error);
  auto r2 = Reader<topics::Election>::Create(two.get(), at2.Callbacks(), &error, 2);
  auto r3 = Reader<topics::Election>::Create(three.get(), at3.Callbacks(), &error, 3);
  auto all = Reader<topics::Election>::Create(three.get(), observer.Callbacks(), &error);
  ASSERT_TRUE(writer && r2 && r3 && all) << error;
  EXPECT_EQ(Reader<topics::State>::Create(two.get(), {}, &error, 2), nullptr);
  EXPECT_NE(error.find("only the election topic"), std::string::npos) << error;

  auto message = [](types::ElectionKind kind, std::uint32_t term, types::AgentId candidate) {
    types::ElectionMessage m;
    m.sender_id = 1;
    m.kind = kind;
    m.term = term;
    m.candidate_id = candidate;
    m.granted = true;
    m.score = 0.5;
    return m;
  };
  // Leader messages (term 1) until every reader has matched and heard one.
  bool matched = false;
  for (int i = 0; i < 100 && !matched; ++i) {
    ASSERT_TRUE(writer->Write(message(types::ElectionKind::kLeader, 1, 1)));
    matched = at2.WaitForTerm(1, 50ms) && at3.WaitForTerm(1, 50ms) && observer.WaitForTerm(1, 50ms);
  }
  ASSERT_TRUE(matched) << "the readers never matched";
  ASSERT_TRUE(writer->Write(message(types::ElectionKind::kVote, 2, 2)));
  ASSERT_TRUE(writer->Write(message(types::ElectionKind::kPreVoteReply, 3, 3)));
  ASSERT_TRUE(writer->Write(message(types::ElectionKind::kPreVote, 4, 1)));
  ASSERT_TRUE(writer->Write(message(types::ElectionKind::kRequestVote, 5, 1)));
  ASSERT_TRUE(at2.WaitForTerm(5, 5000ms) && at3.WaitForTerm(5, 5000ms) &&
              observer.WaitForTerm(5, 5000ms));
  auto terms = [](ElectionSink* sink) {
    std::lock_guard<std::mutex> lock(sink->mutex);
    std::set<std::uint32_t> t;
    for (const auto& m : sink->samples) t.insert(m.term);
    return t;
  };
  EXPECT_EQ(terms(&at2), (std::set<std::uint32_t>{1, 2, 4, 5})) << "2 hears its vote only";
  EXPECT_EQ(terms(&at3), (std::set<std::uint32_t>{1, 3, 4, 5})) << "3 hears its reply only";
  EXPECT_EQ(terms(&observer), (std::set<std::uint32_t>{1, 2, 3, 4, 5}));
}

INSTANTIATE_TEST_SUITE_P(Discovery,
                         AddressedElectionReader,
                         ::testing::Values(false, true),
                         [](const auto& param_info) {
                           return param_info.param ? "static" : "simple";
                         });

class StaticDiscoveryTest : public ::testing::TestWithParam<Transport> {};

TEST_P(StaticDiscoveryTest, ListedEndpointsMatchWithoutEndpointAnnouncementsLateOnesToo) {
  auto config = [](int id) {
    NodeConfig c = Config(id, GetParam());
    c.static_discovery = true;
    return c;
  };
  std::string error;
  auto a = Node::Create(config(kFirstToolParticipant), &error);
  auto b = Node::Create(config(kFirstToolParticipant + 1), &error);
  ASSERT_TRUE(a && b) << error;
  Sink at_b;
  auto state_reader = Reader<topics::State>::Create(b.get(), at_b.Callbacks(), &error);
  ASSERT_TRUE(state_reader) << error;
  EXPECT_TRUE(Reaches(a.get(), &at_b)) << "listed state endpoints never matched";
  const auto peers = b->DiscoveredLocators();
  EXPECT_EQ(peers.count(StaticParticipantName(kFirstToolParticipant)), 1u)
      << "the peer is not named by its id";

  // An event written before its reader exists reaches that reader when it is created: the
  // endpoint made after the participant's first announcement is matched, and as durable.
  auto event_writer = Writer<topics::EventTopic>::Create(a.get(), &error);
  ASSERT_TRUE(event_writer) << error;
  types::Event e;
  e.source_id = 3;
  e.seq = 7;
  e.code = "test";
  e.text = "written before its reader";
  ASSERT_TRUE(event_writer->Write(e));
  SinkOf<topics::EventTopic> events;
  auto event_reader = Reader<topics::EventTopic>::Create(b.get(), events.Callbacks(), &error);
  ASSERT_TRUE(event_reader) << error;
  ASSERT_TRUE(events.WaitFor([&] { return !events.samples.empty(); }, 10000ms))
      << "a late reader never got the durable event";
  EXPECT_EQ(events.samples[0].text, "written before its reader");

  // A participant under simple discovery matches none of them: the two do not mix.
  auto simple = Node::Create(Config(kFirstToolParticipant + 2, GetParam()), &error);
  ASSERT_TRUE(simple) << error;
  Sink at_simple;
  auto simple_reader = Reader<topics::State>::Create(simple.get(), at_simple.Callbacks(), &error);
  ASSERT_TRUE(simple_reader) << error;
  EXPECT_FALSE(Reaches(a.get(), &at_simple, 20));
}

INSTANTIATE_TEST_SUITE_P(Transports,
                         StaticDiscoveryTest,
                         ::testing::Values(Transport::kUdpLoopback),
                         [](const auto& param_info) {
                           return std::string(ToString(param_info.param));
                         });

TEST(StaticDiscoveryIds, AreUniqueAndPositiveAcrossTheSwarm) {
  std::set<std::uint16_t> ids;
  for (int p = 0; p <= kLastToolParticipant; ++p) {
    for (int t = 0; t < topics::kCount; ++t) {
      for (bool reader : {false, true}) {
        const auto id = StaticUserId(p, t, reader);
        EXPECT_GT(id, 0);
        EXPECT_LE(id, 32767) << "Fast DDS reads user ids as int16";
        EXPECT_TRUE(ids.insert(id).second) << "participant " << p << " topic " << t;
      }
    }
  }
  const std::string xml = StaticEndpointXml({0, 7}, QosTiming{});
  EXPECT_NE(xml.find("<name>swarm.p7</name>"), std::string::npos);
  EXPECT_NE(xml.find("<topicName>swarm/allocation</topicName>"), std::string::npos);
  EXPECT_EQ(xml.find("swarm.p1<"), std::string::npos) << "an unlisted participant";
}

TEST(AddressedFilter, PassesAnswersToTheirCandidateOnly) {
  using K = types::ElectionKind;
  for (const auto kind : {K::kVote, K::kPreVoteReply}) {
    EXPECT_TRUE(AddressedTo(static_cast<std::uint32_t>(kind), 4, 4));
    EXPECT_FALSE(AddressedTo(static_cast<std::uint32_t>(kind), 5, 4));
  }
  for (const auto kind : {K::kLeader, K::kRequestVote, K::kPreVote}) {
    EXPECT_TRUE(AddressedTo(static_cast<std::uint32_t>(kind), 5, 4));
  }
}

// A payload Fast CDR cannot even begin to read: an unknown encapsulation kind, then bytes.
// Fast CDR throws on it, in whichever Fast DDS thread evaluates the filter.
eprosima::fastrtps::rtps::SerializedPayload_t MalformedPayload() {
  eprosima::fastrtps::rtps::SerializedPayload_t p(24);
  const unsigned char bytes[24] = {0x7f, 0x7f, 0x00, 0x00, 0xde, 0xad, 0xbe, 0xef,
                                   0xff, 0xff, 0xff, 0xff, 0x01, 0x02, 0x03, 0x04,
                                   0xff, 0xff, 0xff, 0x7f, 0x00, 0x00, 0x00, 0x00};
  std::memcpy(p.data, bytes, sizeof(bytes));
  p.length = sizeof(bytes);
  p.encapsulation = 0x7f7f;
  return p;
}

TEST(AddressedFilter, AMalformedPayloadNeitherThrowsNorIsFilteredOut) {
  namespace dds = eprosima::fastdds::dds;
  // Given the filter of agent 4's election reader
  dds::IContentFilter* filter = nullptr;
  dds::StackAllocatedSequence<const char*, 1> params;
  params.length(1);
  params[0] = "4";
  msg::ElectionMessagePubSubType type;
  ASSERT_EQ(AddressedFilterFactory::Instance()->create_content_filter(
                kAddressedFilterClass, type.getName(), nullptr, kAddressedFilterExpression, params,
                filter),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  ASSERT_NE(filter, nullptr);
  // When it evaluates a payload that is not CDR at all
  const std::uint64_t before = Guarded<msg::ElectionMessagePubSubType>::undecodable();
  auto payload = MalformedPayload();
  bool passed = false;
  EXPECT_NO_THROW(passed = filter->evaluate(payload, {}, eprosima::fastrtps::rtps::GUID_t()));
  // Then nothing escapes, the sample passes on to its reader (which rejects and counts it),
  // and the undecodable sample is counted
  EXPECT_TRUE(passed);
  EXPECT_EQ(Guarded<msg::ElectionMessagePubSubType>::undecodable(), before + 1);
  AddressedFilterFactory::Instance()->delete_content_filter(kAddressedFilterClass, filter);
}

TEST(NodeConfigTest, RejectsBadDiscoveryServers) {
  NodeConfig c;
  c.participant_id = 1;
  std::string error;
  c.discovery_servers = {"127.0.0.1:11811", "10.0.0.2:11812"};
  EXPECT_TRUE(c.IsValid(&error)) << error;
  c.discovery_servers = {"localhost:11811"};
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_EQ(error, "discovery server must be IPv4:port, got 'localhost:11811'");
  c.discovery_servers = {"127.0.0.1:70000"};
  EXPECT_FALSE(c.IsValid(&error));
  c.discovery_servers = {"127.0.0.1"};
  EXPECT_FALSE(c.IsValid(&error));
  c.discovery_servers = {"127.0.0.1:11811"};
  c.transport = Transport::kShm;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("not shm"), std::string::npos) << error;
}

TEST(NodeConfigTest, StaticDiscoveryNeedsAFixedIdNoServerNoSecurity) {
  NodeConfig c;
  c.participant_id = 1;
  c.static_discovery = true;
  std::string error;
  EXPECT_TRUE(c.IsValid(&error)) << error;
  c.discovery_servers = {"127.0.0.1:11811"};
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("do not mix"), std::string::npos) << error;
  c.discovery_servers.clear();
  c.security_dir = "pki";
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("DDS-Security"), std::string::npos) << error;
  c.security_dir.clear();
  // Only unicast discovery over UDP: Fast DDS 2.9 can crash with two receive threads.
  c.transport = Transport::kShm;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("Fast-DDS#4029"), std::string::npos) << error;
  c.transport = Transport::kLan;
  EXPECT_FALSE(c.IsValid(&error)) << "multicast discovery";
  EXPECT_NE(error.find("unicast discovery over UDP"), std::string::npos) << error;
  c.lan_peers = {"10.0.0.2"};
  EXPECT_TRUE(c.IsValid(&error)) << error;
  c.participant_id = -1;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_EQ(error, "static discovery needs a fixed participant id");
}

TEST(NodeConfigTest, RejectsBadValues) {
  NodeConfig c;
  c.participant_id = 1;
  std::string error;
  EXPECT_TRUE(c.IsValid(&error)) << error;
  c.domain_id = 201;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_EQ(error, "domain id must be in [0, 200], got 201");
  c.domain_id = 1;
  c.participant_id = 120;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_EQ(error, "participant id must be in [0, 119], got 120");
  c.participant_id = 1;
  c.max_agent_id = 100;
  EXPECT_TRUE(c.IsValid(&error)) << "100 agents: " << error;
  c.max_agent_id = 101;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_EQ(error, "max agent id must be in [1, 100], got 101");
}

TEST(QosTest, StatesCarryNoMiddlewareTimersTheirReadersWatchSilence) {
  QosTiming t;
  t.state_period_s = 0.1;
  EXPECT_DOUBLE_EQ(t.state_lease_s(), 0.3);
  EXPECT_DOUBLE_EQ(t.state_deadline_s(), 0.2);
  // No deadline and no liveliness lease: Fast DDS would restart a timer on its event thread
  // for every state written and received. Readers watch silence instead (SilenceWatch).
  for (const auto& [deadline, liveliness, lease] :
       {std::tuple{WriterQos(QosClass::kState, t).deadline(),
                   WriterQos(QosClass::kState, t).liveliness().kind,
                   WriterQos(QosClass::kState, t).liveliness().lease_duration},
        std::tuple{ReaderQos(QosClass::kState, t).deadline(),
                   ReaderQos(QosClass::kState, t).liveliness().kind,
                   ReaderQos(QosClass::kState, t).liveliness().lease_duration}}) {
    EXPECT_EQ(deadline.period, eprosima::fastrtps::c_TimeInfinite);
    EXPECT_EQ(liveliness, eprosima::fastdds::dds::AUTOMATIC_LIVELINESS_QOS);
    EXPECT_EQ(lease, eprosima::fastrtps::c_TimeInfinite);
  }
  const auto w = WriterQos(QosClass::kState, t);
  EXPECT_EQ(w.reliability().kind, eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS);
  const auto d = ReaderQos(QosClass::kDetection, t);
  EXPECT_EQ(d.reliability().kind, eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(d.durability().kind, eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(d.history().depth, 256) << "reports are a stream: no instance per id";
  // More than Fast DDS' default of 10 instances: an 11-agent swarm must all be delivered.
  EXPECT_GE(ReaderQos(QosClass::kState, t).resource_limits().max_instances, 100);
}

// Found by the fuzzer: a payload whose encapsulation header is garbage makes Fast CDR throw a
// BadParamException the generated code does not catch, which would end the process in the
// middleware's thread. The readers' type support drops and counts it instead.
TEST(GuardedType, AnUndecodablePayloadIsDroppedAndCountedNotThrown) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(16);
  const unsigned char bad[8] = {0x7f, 0x33, 0, 0, 1, 2, 3, 4};
  std::memcpy(payload.data, bad, sizeof(bad));
  payload.length = sizeof(bad);
  msg::AgentState sample;
  msg::AgentStatePubSubType raw;
  EXPECT_THROW(raw.deserialize(&payload, &sample), eprosima::fastcdr::exception::Exception)
      << "the generated type support lets it through (if this fails, upstream fixed it)";
  Guarded<msg::AgentStatePubSubType> guarded;
  const auto before = Guarded<msg::AgentStatePubSubType>::undecodable();
  EXPECT_FALSE(guarded.deserialize(&payload, &sample));
  EXPECT_EQ(Guarded<msg::AgentStatePubSubType>::undecodable(), before + 1);
}

}  // namespace
}  // namespace swarm::comms
