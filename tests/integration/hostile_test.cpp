// Hostile samples against a real agent process, on a plain (unsecured) network where anyone
// can write anything: every one is rejected and counted, and the agent tells the operator on
// swarm/event, once per topic and period rather than once per sample.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pki_util.hpp"
#include "support/fixtures.hpp"
#include "support/test_domain.hpp"
#include "swarm/comms/pubsub.hpp"
#include "swarm/mission/scenario.hpp"

namespace swarm::comms {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::string Bin(const std::string& name) { return std::string(SWARM_BIN_DIR) + "/" + name; }

struct Events {
  std::mutex mutex;
  std::vector<types::Event> rejections;  ///< agent 1's sample_rejected events
  bool heard_agent = false;
  std::vector<types::Event> Snapshot() {
    std::lock_guard<std::mutex> lock(mutex);
    return rejections;
  }
};

// A forger copies what it hears: the agents' scenario digest is in every state.
std::uint64_t ScenarioDigest() {
  static const std::uint64_t digest = testing::TestScenario("five_agents.yaml").digest;
  return digest;
}

types::AgentState State(types::AgentId id, std::uint32_t term, std::uint32_t seq) {
  return testing::StateOf(id)
      .Digest(ScenarioDigest())
      .Incarnation(9)
      .Seq(seq)
      .Term(term)
      .At({1, 2, 30});
}

types::ElectionMessage Leader(types::AgentId id, std::uint32_t term) {
  return {id, types::ElectionKind::kLeader, term, id, false, 0.5, 1.0};
}

std::size_t CountTopic(const std::vector<types::Event>& events, const std::string& topic) {
  std::size_t n = 0;
  for (const auto& e : events) n += e.text.find(" " + topic + " sample") != std::string::npos;
  return n;
}

// Over 80 lines: one agent process fed every kind of forged and stale sample in turn, each
// followed by the check of its rejection; kept whole so that each check stands beside its attack.
TEST(Hostile, AnAgentRejectsForgedAndStaleSamplesAndReportsThemOncePerPeriod) {
  const int domain = swarm::testing::PrivateDomain();
  const std::string log =
      fs::temp_directory_path() / ("swarm_hostile_" + std::to_string(getpid()) + ".log");
  const pid_t agent = fork();
  ASSERT_GE(agent, 0);
  if (agent == 0) {
    if (freopen(log.c_str(), "w", stdout) == nullptr || dup2(fileno(stdout), 2) < 0) _exit(127);
    const std::string scenario = testing::TestData("five_agents.yaml");
    execl(Bin("swarm_agent").c_str(), "swarm_agent", "--id", "1", "--scenario", scenario.c_str(),
          "--wait-start", "--domain", std::to_string(domain).c_str(), nullptr);
    _exit(127);
  }
  NodeConfig config;
  config.name = "hostile";
  config.domain_id = domain;
  config.participant_id = kFirstToolParticipant;
  config.max_agent_id = 5;
  std::string error;
  auto node = Node::Create(config, &error);
  ASSERT_TRUE(node) << error;
  Events events;
  Reader<topics::EventTopic>::Callbacks ecb;
  ecb.on_sample = [&](const types::Event& e, const SampleMeta&) {
    std::lock_guard<std::mutex> lock(events.mutex);
    if (e.source_id == 1 && e.code == "sample_rejected") events.rejections.push_back(e);
  };
  Reader<topics::State>::Callbacks scb;
  scb.on_sample = [&](const types::AgentState& s, const SampleMeta&) {
    std::lock_guard<std::mutex> lock(events.mutex);
    if (s.agent_id == 1) events.heard_agent = true;
  };
  auto event_r = Reader<topics::EventTopic>::Create(node.get(), ecb, &error);
  auto state_r = Reader<topics::State>::Create(node.get(), scb, &error);
  auto state_w = Writer<topics::State>::Create(node.get(), &error);
  auto election_w = Writer<topics::Election>::Create(node.get(), &error);
  ASSERT_TRUE(event_r && state_r && state_w && election_w) << error;
  for (int i = 0; i < 300; ++i) {
    {
      std::lock_guard<std::mutex> lock(events.mutex);
      if (events.heard_agent) break;
    }
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_TRUE(events.heard_agent) << "the agent never came up";
  std::this_thread::sleep_for(500ms);  // its readers match ours

  // Given an agent 4 that has stated term 6 and led term 7 (a forger speaks for it: there is
  // no security on this network)
  std::uint32_t seq = 0;
  state_w->Write(State(4, 6, ++seq));
  election_w->Write(Leader(4, 7));
  std::this_thread::sleep_for(200ms);
  // When 2 s of hostile traffic follow: invalid samples, a term past the bound, and agent 4
  // going back in term (a replay of its old state and its old leader claim)
  for (int i = 0; i < 100; ++i) {
    msg::AgentState bad = ToIdl(State(3, 1, ++seq));
    bad.pos_enu_m({std::numeric_limits<double>::quiet_NaN(), 0, 0});
    state_w->WriteRaw(&bad);
    msg::ElectionMessage huge = ToIdl(Leader(5, 1));
    huge.term(0xFFFFFFF0u);
    election_w->WriteRaw(&huge);
    // ids no scenario agent has (valid on the wire, not in this mission)
    state_w->Write(State(101, 0, ++seq));
    state_w->Write(State(65535, 0, ++seq));
    state_w->Write(State(4, 2, ++seq));
    election_w->Write(Leader(4, 3));
    std::this_thread::sleep_for(20ms);
  }
  // Then the agent says so at once, once per topic...
  std::vector<types::Event> seen;
  for (int i = 0;
       i < 150 && (CountTopic(seen, "swarm/state") == 0 || CountTopic(seen, "swarm/election") == 0);
       ++i) {
    std::this_thread::sleep_for(20ms);
    seen = events.Snapshot();
  }
  ASSERT_GE(CountTopic(seen, "swarm/state"), 1u) << "no report of the rejected states";
  ASSERT_GE(CountTopic(seen, "swarm/election"), 1u) << "no report of the rejected claims";
  // ...not once per sample: 400 rejections in 2 s make at most two reports a topic.
  EXPECT_LE(CountTopic(seen, "swarm/state"), 2u);
  EXPECT_LE(CountTopic(seen, "swarm/election"), 2u);
  // And within the next period the counts and the reasons arrive.
  std::string texts;
  for (int i = 0; i < 400; ++i) {
    seen = events.Snapshot();
    texts.clear();
    for (const auto& e : seen) texts += e.text + "\n";
    if (texts.find("states term 2 after term 6") != std::string::npos &&
        texts.find("claims to lead term 3 after leading term 7") != std::string::npos) {
      break;
    }
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_NE(texts.find("states term 2 after term 6"), std::string::npos) << texts;
  EXPECT_NE(texts.find("claims to lead term 3 after leading term 7"), std::string::npos) << texts;
  EXPECT_LE(seen.size(), 6u) << texts;
  for (const auto& e : seen) EXPECT_EQ(e.severity, types::Severity::kWarning);

  kill(agent, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(agent, &status, 0), agent);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  // Every rejection is in the agent's log, with its reason.
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("pos_enu_m is not finite"), std::string::npos);
  EXPECT_NE(text.find("term 4294967280 at or above the bound"), std::string::npos);
  EXPECT_NE(text.find("agent 101 is not in the scenario"), std::string::npos);
  EXPECT_NE(text.find("agent 65535 is not in the scenario"), std::string::npos);
  fs::remove(log);
}

// A type support that writes given bytes as an election message: what a foreign participant
// that speaks no CDR (or means harm) puts on the wire.
class RawElection : public eprosima::fastdds::dds::TopicDataType {
 public:
  RawElection() {
    setName(msg::ElectionMessagePubSubType().getName());
    m_typeSize = 256;
    m_isGetKeyDefined = true;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto* bytes = static_cast<std::vector<std::uint8_t>*>(data);
    std::memcpy(payload->data, bytes->data(), bytes->size());
    payload->length = static_cast<std::uint32_t>(bytes->size());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] {
      return static_cast<std::uint32_t>(static_cast<std::vector<std::uint8_t>*>(data)->size());
    };
  }
  void* createData() override { return new std::vector<std::uint8_t>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<std::uint8_t>*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool) override {
    *handle = eprosima::fastrtps::rtps::InstanceHandle_t();
    handle->value[0] = 2;
    return true;
  }
};

// What the hostile node hears of the swarm it attacks.
struct Heard {
  std::mutex mutex;
  std::map<types::AgentId, types::AgentState> states;
  std::map<types::AgentId, types::AgentState> Snapshot() {
    std::lock_guard<std::mutex> lock(mutex);
    return states;
  }
};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Who attacks a mission: an outsider on an unsecured network (it may speak for any agent), or
// an insider holding agent 3's identity on a secured one (it may speak for agent 3 only).
struct Attacker {
  std::string name;
  std::string security_dir;  // empty: no security
  std::string identity;
  types::AgentId leader_claim_as, state_copy_of;
  types::AgentId coverage_as;  // 0: no forged coverage
  types::AgentId reporter;
  bool rogue_commands;  // malformed operator commands (only ground stations may, under security)
};

// Runs mission_3 with its ground station under `who`'s attacks (3 s of everything at once, once
// the swarm searches), and checks that it completes with every survivor found, nobody crashed,
// and every attack rejected and counted. Over 80 lines: one test read top to bottom (set up,
// attack, then the checks), kept whole so that each assertion stands beside what it checks.
void RunAttackedMission(const Attacker& who) {
  const int domain = swarm::testing::PrivateDomain();
  const std::string dir =
      fs::temp_directory_path() / ("swarm_hostile_" + who.name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scenario = testing::TestData("mission_3.yaml");
  std::vector<std::string> args = {
      Bin("swarm_launch"), "--scenario",           scenario,      "--run-dir", dir + "/run",
      "--domain",          std::to_string(domain), "--transport", "udp"};
  if (!who.security_dir.empty()) {
    args.push_back("--security");
    args.push_back(who.security_dir);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out = dir + "/launcher.out";
  const pid_t launcher = fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    if (freopen(out.c_str(), "w", stdout) == nullptr || dup2(fileno(stdout), 2) < 0) _exit(127);
    execv(argv[0], argv.data());
    _exit(127);
  }
  NodeConfig config;
  config.name = who.name;
  config.domain_id = domain;
  config.participant_id = kFirstToolParticipant + 3;
  config.max_agent_id = 3;
  config.security_dir = who.security_dir;
  config.security_identity = who.identity;
  std::string error;
  auto node = Node::Create(config, &error);
  ASSERT_TRUE(node) << error;
  config.name = who.name + "_raw";
  config.participant_id = kFirstToolParticipant + 4;
  auto raw_node = Node::Create(config, &error);
  ASSERT_TRUE(raw_node) << error;
  Heard heard;
  Reader<topics::State>::Callbacks scb;
  scb.on_sample = [&](const types::AgentState& s, const SampleMeta&) {
    std::lock_guard<std::mutex> lock(heard.mutex);
    heard.states[s.agent_id] = s;
  };
  auto state_r = Reader<topics::State>::Create(node.get(), scb, &error);
  auto state_w = Writer<topics::State>::Create(node.get(), &error);
  auto election_w = Writer<topics::Election>::Create(node.get(), &error);
  auto coverage_w = Writer<topics::Coverage>::Create(node.get(), &error);
  auto detection_w = Writer<topics::DetectionTopic>::Create(node.get(), &error);
  std::unique_ptr<Writer<topics::Command>> command_w;
  if (who.rogue_commands) {
    command_w = Writer<topics::Command>::Create(node.get(), &error);
    ASSERT_TRUE(command_w) << error;
  }
  ASSERT_TRUE(state_r && state_w && election_w && coverage_w && detection_w) << error;
  auto* raw_topic = raw_node->GetTopic(
      topics::Election::kName, eprosima::fastdds::dds::TypeSupport(new RawElection()), &error);
  ASSERT_NE(raw_topic, nullptr) << error;
  auto raw_qos = WriterQos(QosClass::kElection, config.timing);
  // No writer-side filtering: the agents' own filters must face the bytes.
  raw_qos.writer_resource_limits().reader_filters_allocation =
      eprosima::fastrtps::ResourceLimitedContainerConfig(0, 0, 0);
  auto* raw_w = raw_node->publisher()->create_datawriter(raw_topic, raw_qos, nullptr);
  ASSERT_NE(raw_w, nullptr);
  // When the swarm is searching (every agent heard past mission time 20 s)
  std::map<types::AgentId, types::AgentState> agents;
  for (int i = 0; i < 1500; ++i) {
    agents = heard.Snapshot();
    bool searching = agents.size() == 3;
    for (const auto& [id, st] : agents) searching = searching && st.mission_time_s > 20.0;
    if (searching) break;
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_EQ(agents.size(), 3u) << ReadAll(out);
  // Then the outsider attacks, for 3 s, with everything at once
  const types::AgentState victim = agents.at(who.state_copy_of);
  std::uint32_t counter = 0;
  const auto until = std::chrono::steady_clock::now() + 3s;
  while (std::chrono::steady_clock::now() < until) {
    // a malformed payload on the election topic (it once aborted every agent)
    std::vector<std::uint8_t> junk = {0x7f, 0x7f, 0x00, 0x00, 0xde, 0xad, 0xbe, 0xef,
                                      0xff, 0xff, 0xff, 0xff, 0x01, 0x02, 0x03, 0x04,
                                      0xff, 0xff, 0xff, 0x7f, 0x00, 0x00, 0x00, 0x00};
    raw_w->write(&junk);
    // a leader claim just under the term bound, and one at it
    election_w->Write(Leader(who.leader_claim_as, types::kMaxTerm - 1));
    msg::ElectionMessage at_bound = ToIdl(Leader(who.leader_claim_as, 1));
    at_bound.term(types::kMaxTerm);
    election_w->WriteRaw(&at_bound);
    // an agent's state copied, with a huge term (it once evicted that agent for good)
    types::AgentState forged = victim;
    forged.seq = victim.seq + 1000 + counter;
    forged.term = types::kMaxTerm - 1;
    state_w->Write(forged);
    // coverage of every cell (it once ended the search at once)
    if (who.coverage_as != types::kNoAgent) {
      types::CoverageState all;
      all.agent_id = who.coverage_as;
      all.seq = 100000 + counter;
      all.mission_time_s = victim.mission_time_s;
      all.origin_W = {0, 0};
      all.cell_size_m = 5.0;
      all.cols = 60;
      all.rows = 60;
      all.swept_bits.assign(60 * 60 / 8, 0xff);
      coverage_w->Write(all);
    }
    // malformed operator commands to every agent: an unknown kind, a start without an epoch, a
    // re-task without a region
    if (command_w) {
      for (const int kind :
           {1000, static_cast<int>(msg::CMD_START), static_cast<int>(msg::CMD_RETASK)}) {
        types::MissionCommand c;
        c.command_id = 900000 + counter;
        c.time_scale = 1.0;
        msg::MissionCommand raw = ToIdl(c);
        raw.kind(static_cast<msg::CommandKind>(kind));
        raw.epoch_unix_ns(0);
        command_w->WriteRaw(&raw);
      }
    }
    // and survivor reports under fresh ids, as fast as the writer takes them
    for (int k = 0; k < 20; ++k) {
      types::Detection d;
      d.detection_id = types::MakeDetectionId(who.reporter, 0xbeef, ++counter);
      d.reporter_id = who.reporter;
      d.mission_time_s = victim.mission_time_s;
      d.p_W = {290, 290, 0};
      d.confidence = 0.99;
      d.looks = 3;
      detection_w->Write(d);
    }
    std::this_thread::sleep_for(2ms);
  }
  // Then the mission completes all the same, with every survivor found and nobody crashed
  int status = 0;
  for (int i = 0; i < 1800 && waitpid(launcher, &status, WNOHANG) == 0; ++i) {
    std::this_thread::sleep_for(100ms);
  }
  ASSERT_TRUE(WIFEXITED(status)) << ReadAll(out);
  EXPECT_EQ(WEXITSTATUS(status), 0) << ReadAll(out);
  const auto summary = nlohmann::json::parse(ReadAll(dir + "/run/summary.json"));
  const auto& mission = summary["mission"];
  EXPECT_TRUE(mission["complete"].get<bool>()) << mission["reasons"].dump();
  EXPECT_DOUBLE_EQ(mission["coverage"].get<double>(), 1.0);
  EXPECT_EQ(mission["survivors_found"], 3);
  // and no forged claim cut the search short: no search of this area ends before its bound
  EXPECT_GE(mission["search_complete_s"].get<double>(),
            mission["search_lower_bound_s"].get<double>());
  if (who.coverage_as != types::kNoAgent) {
    EXPECT_GT(mission["implausible_coverage_claims"].get<int>(), 0) << "the forged grid was seen";
  }
  // the attacker's reports got no further than its quota of new ids
  EXPECT_GE(counter, 1000u);
  EXPECT_LE(mission["detections"].size(), 3u + 64u + 20u) << "of " << counter << " sent";
  for (const auto& c : nlohmann::json::parse(ReadAll(dir + "/run/launch.json"))) {
    EXPECT_TRUE(c["clean"].get<bool>()) << c.dump();
  }
  // And the ground station recorded the rejections, topic by topic
  std::map<std::string, int> rejected;
  int commands_refused = 0;  // agents' reports of rejected swarm/command samples
  std::ifstream log(dir + "/run/gs_log.jsonl");
  for (std::string line; std::getline(log, line);) {
    const auto rec = nlohmann::json::parse(line, nullptr, false);
    if (rec.is_discarded()) continue;
    if (rec.value("kind", "") == "rejected") ++rejected[rec["topic"]];
    if (rec.value("topic", "") == "swarm/event" && rec.value("kind", "") == "sample" &&
        rec["sample"].value("code", "") == "sample_rejected" &&
        rec["sample"].value("text", "").find("swarm/command") != std::string::npos) {
      ++commands_refused;
    }
  }
  if (who.rogue_commands) {
    EXPECT_GT(commands_refused, 0) << "no agent reported the commands";
  }
  EXPECT_GT(rejected["swarm/election"], 0);
  EXPECT_GT(rejected["swarm/state"], 0);
  EXPECT_GT(rejected["swarm/detection"], 500);
  // A failed run keeps its directory (logs, summary, report) for whoever looks into it.
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(Hostile, AMissionUnderAttackFromAnOutsiderCompletesAndEveryAttackIsRejected) {
  // No security: the outsider speaks for whom it likes.
  RunAttackedMission({"outsider", "", "", 2, 3, 1, 1, true});
}

TEST(Hostile, AMissionUnderAttackFromAnInsiderCompletesAndEveryAttackIsRejected) {
  // Security on: a process holding agent 3's identity speaks for agent 3 (anything it says for
  // others is rejected by the identity check, tested in Security.*). It forges no coverage: if
  // agent 3 is elected, its claims are the leader's, which the swarm believes (docs/security.md).
  const std::string pki = swarm::testing::MakePki("insider");
  RunAttackedMission({"insider", pki, "agent3", 3, 3, types::kNoAgent, 3, false});
  fs::remove_all(pki);
}

}  // namespace
}  // namespace swarm::comms
