// DDS-Security with the PKI swarm_pki makes: secured participants talk; one without
// credentials, and one with a certificate from another CA, receive nothing and reach nobody
// (asserted from both sides); an agent's permissions do not let it command; a secured mission
// completes.
#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "pki_util.hpp"
#include "support/fixtures.hpp"
#include "support/test_domain.hpp"
#include "swarm/app/process.hpp"
#include "swarm/comms/pubsub.hpp"
#include "swarm/comms/security.hpp"

namespace swarm::comms {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::string Bin(const std::string& name) { return std::string(SWARM_BIN_DIR) + "/" + name; }

using swarm::testing::MakePki;

NodeConfig Config(int participant_id, const std::string& security_dir) {
  NodeConfig c;
  c.name = "sec_" + std::to_string(participant_id);
  c.domain_id = swarm::testing::PrivateDomain();
  c.participant_id = participant_id;
  c.max_agent_id = 4;
  c.security_dir = security_dir;
  return c;
}

// States received, by the agent id they carry (a participant hears its own writers too).
struct Count {
  std::mutex mutex;
  std::map<types::AgentId, int> by_agent;
  Reader<topics::State>::Callbacks Callbacks() {
    Reader<topics::State>::Callbacks cb;
    cb.on_sample = [this](const types::AgentState& s, const SampleMeta&) {
      std::lock_guard<std::mutex> lock(mutex);
      ++by_agent[s.agent_id];
    };
    cb.on_rejected = [this](const std::string& why, const SampleMeta&) {
      std::lock_guard<std::mutex> lock(mutex);
      rejections.push_back(why);
    };
    return cb;
  }
  std::vector<std::string> rejections;
  std::size_t Rejected() {
    std::lock_guard<std::mutex> lock(mutex);
    return rejections.size();
  }
  int From(types::AgentId id) {
    std::lock_guard<std::mutex> lock(mutex);
    return by_agent.count(id) ? by_agent[id] : 0;
  }
};

types::AgentState State(types::AgentId id, std::uint32_t seq) {
  return testing::StateOf(id).Incarnation(1).Seq(seq).At({1, 2, 30});
}

TEST(Security, PkiFilesArePrivateAndCheck) {
  const std::string dir = MakePki("files");
  struct stat st {};
  ASSERT_EQ(stat(dir.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0700u);
  for (const auto& name : {"ca", "agent1", "gs", "tools"}) {
    ASSERT_EQ(stat((dir + "/" + name + "_key.pem").c_str(), &st), 0) << name;
    EXPECT_EQ(st.st_mode & 0777, 0600u) << name;
  }
  std::string out;
  EXPECT_EQ(app::RunCommand({Bin("swarm_pki"), "check", "--dir", dir}, &out), 0) << out;
  // A second init keeps what is there: the CA is not replaced.
  std::ifstream before(dir + "/ca_cert.pem");
  const std::string ca((std::istreambuf_iterator<char>(before)), std::istreambuf_iterator<char>());
  EXPECT_EQ(app::RunCommand({Bin("swarm_pki"), "init", "--dir", dir, "--agents", "1", "4"}, &out),
            0)
      << out;
  std::ifstream after(dir + "/ca_cert.pem");
  EXPECT_EQ(ca,
            std::string((std::istreambuf_iterator<char>(after)), std::istreambuf_iterator<char>()));
  EXPECT_TRUE(fs::exists(dir + "/agent4_cert.pem"));
  // Rotation retires the old identity and the new one still checks.
  EXPECT_EQ(app::RunCommand({Bin("swarm_pki"), "rotate", "--dir", dir, "--name", "agent2"}, &out),
            0)
      << out;
  EXPECT_TRUE(fs::exists(dir + "/retired"));
  EXPECT_EQ(app::RunCommand({Bin("swarm_pki"), "check", "--dir", dir}, &out), 0) << out;
  fs::remove_all(dir);
}

TEST(Security, OutsidersNeitherHearNorAreHeard) {
  const std::string pki = MakePki("swarm");
  const std::string foreign = MakePki("foreign");  // same names, another CA
  std::string error;
  auto agent = Node::Create(Config(1, pki), &error);
  ASSERT_TRUE(agent) << error;
  auto gs = Node::Create(Config(0, pki), &error);
  ASSERT_TRUE(gs) << error;
  auto plain = Node::Create(Config(kFirstToolParticipant, ""), &error);
  ASSERT_TRUE(plain) << error;
  auto stranger = Node::Create(Config(2, foreign), &error);
  ASSERT_TRUE(stranger) << error;

  Count at_gs, at_plain, at_stranger;
  auto gs_r = Reader<topics::State>::Create(gs.get(), at_gs.Callbacks(), &error);
  auto plain_r = Reader<topics::State>::Create(plain.get(), at_plain.Callbacks(), &error);
  auto stranger_r = Reader<topics::State>::Create(stranger.get(), at_stranger.Callbacks(), &error);
  auto agent_w = Writer<topics::State>::Create(agent.get(), &error);
  auto plain_w = Writer<topics::State>::Create(plain.get(), &error);
  auto stranger_w = Writer<topics::State>::Create(stranger.get(), &error);
  ASSERT_TRUE(gs_r && plain_r && stranger_r && agent_w && plain_w && stranger_w) << error;

  // The swarm's own agent reaches its ground station (the control): up to 30 s for the
  // authentication handshakes, which took longer than 4 s with both cores busy.
  std::uint32_t seq = 0;
  for (int i = 0; i < 1500 && at_gs.From(1) < 5; ++i) {
    agent_w->Write(State(1, ++seq));
    plain_w->Write(State(9, seq));
    stranger_w->Write(State(2, seq));
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_GE(at_gs.From(1), 5) << "secured participants matched";
  const int from_agent = at_gs.From(1);
  // Outsiders keep writing for another second at least, and on (up to 10 s, on a busy machine)
  // until the agent's next 40 have arrived and the outsiders hear their own: nothing of theirs
  // reaches the swarm, nothing of the swarm reaches them.
  const auto done = [&] {
    return at_gs.From(1) >= from_agent + 40 && at_plain.From(9) > 0 && at_stranger.From(2) > 0;
  };
  for (int i = 0; i < 500 && (i < 50 || !done()); ++i) {
    agent_w->Write(State(1, ++seq));
    plain_w->Write(State(9, seq));
    stranger_w->Write(State(2, seq));
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(at_plain.From(1), 0) << "a participant without credentials heard the swarm";
  EXPECT_EQ(at_stranger.From(1), 0) << "a participant of another CA heard the swarm";
  EXPECT_EQ(at_gs.From(9), 0) << "the ground station heard a participant without credentials";
  EXPECT_EQ(at_gs.From(2), 0) << "the ground station heard a participant of another CA";
  EXPECT_GE(at_gs.From(1), from_agent + 40) << "the agent kept reaching the ground station";
  // The outsiders' own writers reach their own readers: their endpoints work.
  EXPECT_GT(at_plain.From(9), 0);
  EXPECT_GT(at_stranger.From(2), 0);
  fs::remove_all(pki);
  fs::remove_all(foreign);
}

TEST(Security, AnAgentSpeakingForAnotherIsRejectedAndCounted) {
  const std::string pki = MakePki("impersonation");
  std::string error;
  auto agent2 = Node::Create(Config(2, pki), &error);
  auto gs = Node::Create(Config(0, pki), &error);
  ASSERT_TRUE(agent2 && gs) << error;
  Count at_gs;
  auto gs_r = Reader<topics::State>::Create(gs.get(), at_gs.Callbacks(), &error);
  auto w = Writer<topics::State>::Create(agent2.get(), &error);
  ASSERT_TRUE(gs_r && w) << error;
  std::uint32_t seq = 0;
  for (int i = 0; i < 1500 && (at_gs.From(2) < 5 || at_gs.Rejected() < 5); ++i) {
    w->Write(State(2, ++seq));  // its own state
    w->Write(State(1, seq));    // agent 1's, forged
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_GE(at_gs.From(2), 5) << "agent 2's own states arrive";
  EXPECT_EQ(at_gs.From(1), 0) << "agent 2 spoke for agent 1 and was believed";
  ASSERT_GE(at_gs.Rejected(), 5u);
  EXPECT_NE(at_gs.rejections[0].find("speaks for agent 1 but its writer authenticated as 'agent2'"),
            std::string::npos)
      << at_gs.rejections[0];
  EXPECT_EQ(gs_r->counters().rejected, at_gs.Rejected());
  fs::remove_all(pki);
}

TEST(Security, OnlyGroundStationsCommandAndFaultsAreAGrantOfTheirOwn) {
  std::string error;
  {
    // The participants of one authority are gone before those of the next are made, so no
    // handshake across authorities runs here (OutsidersNeitherHearNorAreHeard tests that).
    const std::string pki = MakePki("grants");
    auto agent = Node::Create(Config(1, pki), &error);
    auto gs = Node::Create(Config(0, pki), &error);
    auto tools = Node::Create(Config(kFirstToolParticipant, pki), &error);
    ASSERT_TRUE(agent && gs && tools) << error;
    EXPECT_TRUE(Writer<topics::Command>::Create(gs.get(), &error)) << error;
    EXPECT_FALSE(Writer<topics::Command>::Create(agent.get(), &error))
        << "an agent may not command";
    EXPECT_FALSE(Writer<topics::Fault>::Create(tools.get(), &error))
        << "fault injection is not granted by default";
    EXPECT_FALSE(Writer<topics::Fault>::Create(gs.get(), &error));
    fs::remove_all(pki);
  }

  const std::string with_faults = MakePki("grants_faults", true);
  auto tools2 = Node::Create(Config(kFirstToolParticipant + 1, with_faults), &error);
  ASSERT_TRUE(tools2) << error;
  EXPECT_TRUE(Writer<topics::Fault>::Create(tools2.get(), &error)) << error;
  fs::remove_all(with_faults);
}

TEST(Security, ASecuredMissionCompletes) {
  const std::string pki = MakePki("mission");
  const std::string dir = fs::temp_directory_path() / ("swarm_secured_" + std::to_string(getpid()));
  fs::remove_all(dir);
  std::string out;
  const int rc = app::RunCommand(
      {"timeout", "150", Bin("swarm_launch"), "--scenario",
       std::string(SWARM_SOURCE_DIR) + "/tests/data/mission_3.yaml", "--run-dir", dir, "--domain",
       std::to_string(swarm::testing::PrivateDomain()), "--security", pki},
      &out);
  ASSERT_EQ(rc, 0) << out;
  std::ifstream in(dir + "/summary.json");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("\"reason\": \"until\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"coverage\": 1.0"), std::string::npos) << summary;
  fs::remove_all(pki);
  fs::remove_all(dir);
}

TEST(Security, MissingFilesAreNamed) {
  std::string error;
  auto node = Node::Create(Config(3, "/nonexistent/pki"), &error);
  EXPECT_FALSE(node);
  EXPECT_NE(error.find("/nonexistent/pki/ca_cert.pem: missing or unreadable"), std::string::npos)
      << error;
  EXPECT_NE(error.find("agent3"), std::string::npos) << error;
}

}  // namespace
}  // namespace swarm::comms
