// Hostile samples against a real agent process, on a plain (unsecured) network where anyone
// can write anything: every one is rejected and counted, and the agent tells the operator on
// swarm/event, once per topic and period rather than once per sample.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "../test_domain.hpp"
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
  static const std::uint64_t digest =
      mission::LoadScenarioFile(std::string(SWARM_SOURCE_DIR) + "/tests/data/five_agents.yaml")
          .digest;
  return digest;
}

types::AgentState State(types::AgentId id, std::uint32_t term, std::uint32_t seq) {
  types::AgentState s;
  s.scenario_digest = ScenarioDigest();
  s.agent_id = id;
  s.incarnation = 9;
  s.seq = seq;
  s.term = term;
  s.p_W = {1, 2, 30};
  return s;
}

types::ElectionMessage Leader(types::AgentId id, std::uint32_t term) {
  return {id, types::ElectionKind::kLeader, term, id, false, 0.5, 1.0};
}

std::size_t CountTopic(const std::vector<types::Event>& events, const std::string& topic) {
  std::size_t n = 0;
  for (const auto& e : events) n += e.text.find(" " + topic + " sample") != std::string::npos;
  return n;
}

TEST(Hostile, AnAgentRejectsForgedAndStaleSamplesAndReportsThemOncePerPeriod) {
  const int domain = swarm::testing::PrivateDomain();
  const std::string log =
      fs::temp_directory_path() / ("swarm_hostile_" + std::to_string(getpid()) + ".log");
  const pid_t agent = fork();
  ASSERT_GE(agent, 0);
  if (agent == 0) {
    if (freopen(log.c_str(), "w", stdout) == nullptr || dup2(fileno(stdout), 2) < 0) _exit(127);
    const std::string scenario = std::string(SWARM_SOURCE_DIR) + "/tests/data/five_agents.yaml";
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
  fs::remove(log);
}

}  // namespace
}  // namespace swarm::comms
