// A mission across hosts, on a laboratory network of namespaces the launcher builds and
// removes: three hosts of three agents and a ground-station host (tests/data/three_hosts.yaml),
// one of whose clocks runs 300 ms ahead. Mid-mission one host's link goes down: the others
// lose its agents, re-allocate their area and complete the mission; after the link comes back
// its agents rejoin and the whole swarm follows one leader. Once with multicast discovery and
// once through discovery servers (a primary and a backup). Skips where namespaces cannot be
// made (not root, no ip or nft).
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "process_util.hpp"
#include "support/test_domain.hpp"

namespace swarm::testing {
namespace {

using nlohmann::json;

constexpr int kSkipped = 77;  // swarm_launch --netns where no lab can be made

struct Outcome {
  json summary;
  std::vector<json> log;
  std::string output;
};

// Runs nine_agents.yaml on three_hosts.yaml with bravo's link down from mission time 40 s for
// 60 s. Returns false (and skips) where no lab can be made.
bool RunAcrossHosts(const std::string& discovery,
                    Outcome* out,
                    const std::vector<std::string>& extra = {}) {
  const std::string dir =
      TempDir("multihost_" + discovery + (extra.empty() ? "" : "_" + extra.front().substr(2))) +
      "/run";
  std::vector<std::string> argv = {Bin("swarm_launch"),
                                   "--scenario",
                                   Source("tests/data/nine_agents.yaml"),
                                   "--hosts",
                                   Source("tests/data/three_hosts.yaml"),
                                   "--netns",
                                   "--discovery",
                                   discovery,
                                   "--run-dir",
                                   dir,
                                   "--domain",
                                   std::to_string(PrivateDomain()),
                                   "--link-down",
                                   "bravo:40:60"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const CommandResult r = RunProgram(argv, 180.0);
  out->output = r.output;
  if (r.exit_code == kSkipped) return false;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  out->summary = json::parse(ReadFile(dir + "/summary.json"), nullptr, false);
  out->log = ReadJsonLines(dir + "/gs_log.jsonl");
  return true;
}

void ExpectTheSwarmCarriedOn(const Outcome& o) {
  // Every agent of every host discovered, and the mission complete with the whole area swept.
  ASSERT_FALSE(o.summary.is_discarded()) << o.output;
  EXPECT_EQ(o.summary["reason"], "until") << o.output;
  EXPECT_EQ(o.summary["discovered_agents"], 9);
  EXPECT_DOUBLE_EQ(o.summary["mission"]["coverage"].get<double>(), 1.0);
  EXPECT_NE(o.output.find("host bravo's link down"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("host bravo's link up"), std::string::npos) << o.output;

  // Bravo's agents (4, 5, 6) lost, and an allocation after that leaves them out; they rejoin.
  std::map<int, double> lost, rejoined;
  double realloc_t = -1.0;
  std::map<int, json> last_state;
  for (const auto& r : o.log) {
    const std::string kind = r.value("kind", "");
    if (kind == "member") {
      const int id = r["agent_id"].get<int>();
      if (r["event"] == "lost" && !lost.count(id)) lost[id] = r["t_s"].get<double>();
      if (r["event"] == "rejoined" && lost.count(id)) rejoined[id] = r["t_s"].get<double>();
    }
    if (kind != "sample") continue;
    if (r["topic"] == "swarm/state") last_state[r["sample"]["agent_id"].get<int>()] = r["sample"];
    if (r["topic"] == "swarm/allocation" && lost.size() == 3 && realloc_t < 0.0) {
      std::set<int> assigned;
      for (const auto& a : r["sample"]["assignments"]) assigned.insert(a["agent_id"].get<int>());
      if (!assigned.count(4) && !assigned.count(5) && !assigned.count(6) && !assigned.empty()) {
        realloc_t = r["t_s"].get<double>();
      }
    }
  }
  for (int id : {4, 5, 6}) {
    EXPECT_TRUE(lost.count(id)) << "agent " << id << " on the cut host was never lost";
    EXPECT_TRUE(rejoined.count(id)) << "agent " << id << " never rejoined after the heal";
  }
  for (int id : {1, 2, 3, 7, 8, 9}) EXPECT_FALSE(lost.count(id)) << "agent " << id << " lost";
  EXPECT_GE(realloc_t, 0.0) << "no allocation without the cut host's agents";

  // Healed: the last word of every agent names one leader, in one term.
  ASSERT_EQ(last_state.size(), 9u);
  std::set<std::pair<int, int>> leaders;
  for (const auto& [id, s] : last_state) {
    leaders.insert({s["leader_id"].get<int>(), s["term"].get<int>()});
  }
  EXPECT_EQ(leaders.size(), 1u) << "after the heal the swarm does not follow one leader";
  EXPECT_NE(leaders.begin()->first, 0);
}

TEST(MultiHost, MulticastDiscoveryAHostCutOffAndHealed) {
  Outcome o;
  if (!RunAcrossHosts("multicast", &o)) GTEST_SKIP() << o.output;
  ExpectTheSwarmCarriedOn(o);
}

// Unicast to the hosts listed: the agents of one host find one another through its own
// address too (they did not, and a leader counting too few members never re-allocated).
TEST(MultiHost, UnicastDiscoveryAHostCutOffAndHealed) {
  Outcome o;
  if (!RunAcrossHosts("unicast", &o)) GTEST_SKIP() << o.output;
  ExpectTheSwarmCarriedOn(o);
}

// Participants found by unicast, endpoints from the topic list: the same across hosts, through
// a cut and a heal.
TEST(MultiHost, StaticDiscoveryAHostCutOffAndHealed) {
  Outcome o;
  if (!RunAcrossHosts("unicast", &o, {"--static-discovery"})) GTEST_SKIP() << o.output;
  ExpectTheSwarmCarriedOn(o);
}

TEST(MultiHost, DiscoveryServersAHostCutOffAndHealed) {
  Outcome o;
  if (!RunAcrossHosts("server", &o)) GTEST_SKIP() << o.output;
  ExpectTheSwarmCarriedOn(o);
  // The primary server on the ground host and the backup on alpha both ran to the end.
  EXPECT_NE(o.output.find("discovery server 0 on ground (pid"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("ended early"), std::string::npos) << o.output;
}

}  // namespace
}  // namespace swarm::testing
