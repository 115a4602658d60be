// The shipped scenarios themselves (tools/scenarios): every one loads, and the case study is
// the thesis' (section 6.5.2). The only tests that read them: every other test flies fixtures
// of tests/data, so tuning a shipped scenario changes no other result.
#include <filesystem>

#include <gtest/gtest.h>

#include "swarm/mission/scenario.hpp"

namespace swarm::mission {
namespace {

namespace fs = std::filesystem;

const std::string kShipped = std::string(SWARM_SOURCE_DIR) + "/tools/scenarios";

TEST(ShippedScenarios, EveryOneLoads) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(kShipped)) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadScenarioFile(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 2) << "no shipped scenarios found in " << kShipped;
}

TEST(ShippedScenarios, TheCaseStudyMatchesTheThesis) {
  // Given the chapter-6 case study file
  const Scenario s = LoadScenarioFile(kShipped + "/case_study.yaml");
  // Then it has 5 searchers and 6 rescuers, UAV starts and base as in thesis 6.5.2.
  int search = 0, rescue = 0;
  for (const auto& a : s.agents) (a.role == types::Role::kSearch ? search : rescue)++;
  EXPECT_EQ(search, 5);
  EXPECT_EQ(rescue, 6);
  EXPECT_EQ(s.agents[0].start_W, Eigen::Vector3d(250, 50, 0));
  EXPECT_EQ(s.agents[4].start_W, Eigen::Vector3d(500, 50, 0));
  EXPECT_EQ(s.base_W, Eigen::Vector2d(500, 0));
  EXPECT_EQ(s.survivors.size(), 10u);
  EXPECT_EQ(s.meeting_points_W.size(), 5u);
  EXPECT_EQ(s.terrain.size(), 2u);
  EXPECT_EQ(s.strategy, Strategy::kHybrid);
  EXPECT_DOUBLE_EQ(s.rescue_height_m, 120.0);
  EXPECT_TRUE(s.comms.leader_relays);
}

}  // namespace
}  // namespace swarm::mission
