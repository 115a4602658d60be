// Every way a campaign file can be wrong is a line naming the file, the line, the field and
// the value (one per mistake); a good one loads with what it says.
#include "campaign_file.hpp"

#include <gtest/gtest.h>

namespace swarm::faults {
namespace {

// The problems a campaign text gives, or none.
std::vector<std::string> Problems(const std::string& text) {
  try {
    ParseCampaignFile(text, "c.yaml");
  } catch (const mission::ScenarioError& e) {
    return e.problems();
  }
  return {};
}

TEST(CampaignFile, AGoodFileLoadsWithWhatItSays) {
  const CampaignFile c = ParseCampaignFile(
      "name: t\nscenario: s.yaml\nseeds: 7\nruns: 2\ntime_scale: 20\n"
      "network: {loss: [0, 0.1], latency_ms: 5}\n"
      "bounds: {leader_within_s: 2}\n"
      "faults:\n  - {action: kill, target: leader, at_s: 30}\n"
      "random: {count: [1, 2], between_s: [10, 50], actions: [freeze, partition]}\n",
      "dir/c.yaml");
  EXPECT_EQ(c.scenario_path, "dir/s.yaml");
  EXPECT_EQ(c.seeds, 7);
  EXPECT_EQ(c.runs, 2);
  EXPECT_EQ(c.time_scale, 20.0);
  EXPECT_DOUBLE_EQ(c.campaign.network.loss_max, 0.1);
  EXPECT_DOUBLE_EQ(c.campaign.network.latency_min_s, 0.005);
  EXPECT_EQ(c.campaign.bounds.leader_within_s, 2.0);
  ASSERT_EQ(c.campaign.timed.size(), 1u);
  EXPECT_EQ(c.campaign.timed[0].at_s, 30.0);
  EXPECT_EQ(c.campaign.random.actions.size(), 2u);
}

TEST(CampaignFile, EachMistakeIsOneLineWithFileLineFieldAndValue) {
  struct Case {
    std::string text, expected;
    std::size_t problems = 1;
  };
  const std::vector<Case> cases = {
      {"scenario: s.yaml\nseeds: 0\n", "c.yaml:2: seeds: must be in [1, 10000000] (got 0)"},
      {"scenario: s.yaml\nseeds: many\n", "c.yaml:2: seeds: must be a whole number (got 'many')"},
      {"scenario: s.yaml\nruns: 2.5\n", "c.yaml:2: runs: must be a whole number (got '2.5')"},
      {"scenario: s.yaml\ntime_scale: 5000\n",
       "c.yaml:2: time_scale: must be in [0.01, 1000] (got 5000)"},
      {"scenario: s.yaml\nsedes: 3\n",
       "c.yaml:2: sedes: unknown key; expected one of: bounds, description, faults, max_mission_s, "
       "name, network, random, runs, scenario, seeds, time_scale (got 'sedes')"},
      {"seeds: 3\n", "c.yaml:1: scenario: required: the scenario file, relative to this file"},
      {"scenario: ''\n", "c.yaml:1: scenario: required: the scenario file, relative to this file"},
      {"scenario: s.yaml\nnetwork: {loss: [0.5, 0.1]}\n",
       "c.yaml:2: network.loss: must be [min, max] with 0 <= min <= max <= 0.9 (got [0.5, 0.1])"},
      {"scenario: s.yaml\nnetwork: {loss: [0.1, 0.2, 0.3]}\n",
       "c.yaml:2: network.loss: must be a number or a [min, max] pair (got [0.1, 0.2, 0.3])"},
      {"scenario: s.yaml\nfaults: {action: kill}\n", "c.yaml:2: faults: must be a list of faults"},
      {"scenario: s.yaml\nfaults:\n  - {action: kill}\n",
       "c.yaml:3: faults[0].at_s: required: mission time, s"},
      {"scenario: s.yaml\nfaults:\n  - {action: kill, at_s: 3, target: boss}\n",
       "c.yaml:3: faults[0].target: must be one of: id, leader, follower, random, searcher, "
       "rescuer (got 'boss')"},
      {"scenario: s.yaml\nfaults:\n  - {action: kill, at_s: 3, target: id}\n",
       "c.yaml:3: faults[0].id: required with target: id"},
      {"scenario: s.yaml\nfaults:\n  - {action: motor, at_s: 3, index: 4}\n",
       "c.yaml:3: faults[0].index: must be in [0, 3] (got 4)"},
      {"scenario: s.yaml\nrandom: {count: 1}\n",
       "c.yaml:2: random.actions: required: a list of actions"},
      {"scenario: s.yaml\nbounds: {min_separation_m: -1}\n",
       "c.yaml:2: bounds.min_separation_m: must be in [0, 100] (got -1)"},
      {"scenario: [s.yaml\n", "c.yaml:2: not valid YAML"},
      {"- a\n- b\n", "c.yaml:1: the campaign file must be a mapping"},
      // Found by the fuzzer: a fault without an action threw out of the loader.
      // (A misspelt key is two lines: the key unknown, and the action missing.)
      {"scenario: s.yaml\nfaults:\n  - {actoin: kill, at_s: 3}\n",
       "c.yaml:3: faults[0].actoin: unknown key", 2},
      {"scenario: s.yaml\nfaults:\n  - kill\n",
       "c.yaml:3: faults[0]: must be a mapping of keys to values (got 'kill')"},
      {"scenario: s.yaml\nnetwork: lossy\n",
       "c.yaml:2: network: must be a mapping of keys to values (got 'lossy')"},
      {"scenario: s.yaml\nrandom: [kill]\n",
       "c.yaml:2: random: must be a mapping of keys to values (got [kill])"},
  };
  for (const auto& [text, expected, count] : cases) {
    const std::vector<std::string> problems = Problems(text);
    ASSERT_EQ(problems.size(), count) << text;
    EXPECT_EQ(problems[0].substr(0, expected.size()), expected) << text << "\n" << problems[0];
  }
}

TEST(CampaignFile, EveryProblemOfAFileIsListed) {
  const auto problems = Problems("scenario: s.yaml\nseeds: 0\nruns: -1\nbounds: {x: 1}\n");
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[2].find("bounds.x: unknown key"), std::string::npos) << problems[2];
}

}  // namespace
}  // namespace swarm::faults
