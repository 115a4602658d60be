// Scenario loading: the shipped scenarios load, and each kind of bad file is reported with
// file, line, field and value.
#include "swarm/mission/scenario.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "swarm/physics/airframe.hpp"

namespace swarm::mission {
namespace {

const std::string kValid = R"(name: t
seed: 3
time_scale: 10
area: {x_min_m: 0, y_min_m: 0, x_max_m: 100, y_max_m: 200}
base_enu_m: [50, 0]
agents:
  - {id: 1, role: search, start_enu_m: [10, 10, 0]}
  - {id: 2, role: rescue, start_enu_m: [20, 10, 0]}
)";

// Returns the problems ParseScenario reports for `text`, or an empty list if it loads.
std::vector<std::string> Problems(const std::string& text) {
  try {
    ParseScenario(text, "bad.yaml");
  } catch (const ScenarioError& e) {
    return e.problems();
  }
  return {};
}

// Replaces the first occurrence of `from` in the valid scenario.
std::string ValidWith(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(ScenarioTest, ValidTextLoads) {
  const Scenario s = ParseScenario(kValid, "good.yaml");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.seed, 3u);
  EXPECT_DOUBLE_EQ(s.time_scale, 10.0);
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_EQ(s.agents[1].role, types::Role::kRescue);
  EXPECT_EQ(s.agents[1].start_W, Eigen::Vector3d(20, 10, 0));
  EXPECT_DOUBLE_EQ(s.AreaSize(), 20000.0);
  EXPECT_EQ(s.strategy, Strategy::kDistributed);  // the default
  EXPECT_DOUBLE_EQ(s.comms.state_rate_hz, 10.0);
}

TEST(ScenarioTest, UnknownKeyNamesLineAndKey) {
  const auto p = Problems(ValidWith("seed: 3", "sede: 3"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rfind("bad.yaml:2: sede: unknown key; expected one of:", 0), 0u) << p[0];
  EXPECT_NE(p[0].find("(got 'sede')"), std::string::npos) << p[0];
}

TEST(ScenarioTest, UnknownNestedKey) {
  const auto p = Problems(ValidWith("role: search,", "role: search, speed: 3,"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rfind("bad.yaml:7: agents[0].speed: unknown key", 0), 0u) << p[0];
}

TEST(ScenarioTest, WrongType) {
  const auto p = Problems(ValidWith("time_scale: 10", "time_scale: fast"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "bad.yaml:3: time_scale: must be a number (got 'fast')");
}

TEST(ScenarioTest, OutOfRange) {
  const auto p = Problems(ValidWith("time_scale: 10", "time_scale: -4"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "bad.yaml:3: time_scale: must be in [0.01, 1000] (got -4)");
}

TEST(ScenarioTest, ALargeSwarmSpeaksLessOftenAboveFullRateAgents) {
  Scenario s = ParseScenario(kValid, "good.yaml");
  EXPECT_EQ(s.comms.full_rate_agents, 25);
  EXPECT_DOUBLE_EQ(s.TrafficScale(), 1.0);
  while (s.agents.size() < 100) s.agents.push_back(s.agents[0]);
  EXPECT_DOUBLE_EQ(s.TrafficScale(), 4.0);
  s.comms.full_rate_agents = 200;
  EXPECT_DOUBLE_EQ(s.TrafficScale(), 1.0);
  const Scenario raised =
      ParseScenario(ValidWith("agents:", "comms: {full_rate_agents: 1}\nagents:"), "good.yaml");
  EXPECT_EQ(raised.comms.full_rate_agents, 1);
  EXPECT_DOUBLE_EQ(raised.TrafficScale(), 2.0);
  const auto p = Problems(ValidWith("agents:", "comms: {full_rate_agents: 0}\nagents:"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "bad.yaml:6: comms.full_rate_agents: must be in [1, 1000000] (got 0)");
}

TEST(ScenarioTest, DuplicateAgentId) {
  const auto p = Problems(ValidWith("id: 2,", "id: 1,"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "bad.yaml:8: agents[1].id: duplicate agent id (got 1)");
}

TEST(ScenarioTest, AgentsMayStartOutsideTheAreaButNotFarFromIt) {
  // A base beside the area, as at most incidents; one 10 km off is a typo.
  EXPECT_TRUE(Problems(ValidWith("[20, 10, 0]", "[20, 300, 0]")).empty());
  const auto p = Problems(ValidWith("[20, 10, 0]", "[20, 10200, 0]"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0],
            "bad.yaml:8: agents[1].start_enu_m: is 10000 m from the area (at most 5000 m) (got "
            "[20, 10200, 0])");
}

TEST(ScenarioTest, AWindTheAirframeCannotMakeHeadwayInIsRefused) {
  // The thesis airframe tops out at 16.9 m/s level; it is flown in 12.7 m/s. At the search
  // height of 80 m a W20 of 9.3 m/s is 15.8 m/s: it would be blown away from home.
  const physics::Airframe thesis = physics::ThesisAirframe();
  EXPECT_NEAR(physics::MaxLevelAirspeed(thesis), 16.9, 0.05);
  EXPECT_NEAR(physics::FlyableWind(thesis), 0.75 * physics::MaxLevelAirspeed(thesis), 1e-12);
  const std::string windy =
      "seed: 3\nsearch_height_m: 80\nrescue_height_m: 80\n"
      "wind: {speed_20ft_m_s: 9.3, from_direction_deg: 325}";
  const auto p = Problems(ValidWith("seed: 3", windy));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rfind("bad.yaml:5: wind.speed_20ft_m_s: is 15.8 m/s at 80 m above ground", 0), 0u)
      << p[0];
  EXPECT_NE(p[0].find("the thesis airframe"), std::string::npos) << p[0];
  EXPECT_NE(p[0].find("(got 9.3)"), std::string::npos) << p[0];
  // The same wind lower down, or a gentler one, flies.
  EXPECT_TRUE(Problems(ValidWith("seed: 3",
                                 "seed: 3\nsearch_height_m: 80\nrescue_height_m: 80\n"
                                 "wind: {speed_20ft_m_s: 6.5, from_direction_deg: 325}"))
                  .empty());
  // A rescuer's height counts where there is one; without rescuers only the search height.
  const std::string high_rescue =
      "seed: 3\nsearch_height_m: 20\nrescue_height_m: 300\n"
      "wind: {speed_20ft_m_s: 7.5, from_direction_deg: 325}";
  EXPECT_EQ(Problems(ValidWith("seed: 3", high_rescue)).size(), 1u);
  std::string no_rescuer = ValidWith("seed: 3", high_rescue);
  no_rescuer.replace(no_rescuer.find("role: rescue"), 12, "role: search");
  EXPECT_TRUE(Problems(no_rescuer).empty());
  // The heavier SAR airframe is flown in more.
  EXPECT_GT(physics::FlyableWind(physics::Sar15Airframe()), physics::FlyableWind(thesis));
}

TEST(ScenarioTest, AgentOnTheBorderIsInside) {
  EXPECT_TRUE(Problems(ValidWith("[20, 10, 0]", "[0, 200, 0]")).empty());
}

TEST(ScenarioTest, BadRoleListsChoices) {
  const auto p = Problems(ValidWith("role: rescue", "role: medic"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "bad.yaml:8: agents[1].role: must be one of: rescue, search (got 'medic')");
}

TEST(ScenarioTest, RescueDispatchIsRead) {
  const auto p = Problems(ValidWith("seed: 3", "seed: 3\nrescue_dispatch: whenever"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("rescue_dispatch: must be one of: after_search, as_found (got 'whenever')"),
            std::string::npos)
      << p[0];
  const auto s =
      ParseScenario(ValidWith("seed: 3", "seed: 3\nrescue_dispatch: as_found"), "ok.yaml");
  EXPECT_TRUE(s.rescue_as_found);
}

TEST(ScenarioTest, RescueLevelIsReadAndByTheTerrainUnlessSaid) {
  EXPECT_FALSE(ParseScenario(ValidWith("seed: 3", "seed: 3"), "ok.yaml").rescue_fixed_level);
  EXPECT_TRUE(ParseScenario(ValidWith("seed: 3", "seed: 3\nrescue_level: fixed"), "ok.yaml")
                  .rescue_fixed_level);
  const auto p = Problems(ValidWith("seed: 3", "seed: 3\nrescue_level: high"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("rescue_level: must be one of: fixed, terrain (got 'high')"),
            std::string::npos)
      << p[0];
}

TEST(ScenarioTest, BatterySwapIsReadAndNoneUnlessSaid) {
  EXPECT_EQ(ParseScenario(ValidWith("seed: 3", "seed: 3"), "ok.yaml").battery_swap_s, 0.0);
  EXPECT_EQ(
      ParseScenario(ValidWith("seed: 3", "seed: 3\nbattery_swap_s: 90"), "ok.yaml").battery_swap_s,
      90.0);
  const auto p = Problems(ValidWith("seed: 3", "seed: 3\nbattery_swap_s: -5"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("battery_swap_s"), std::string::npos) << p[0];
  EXPECT_NE(p[0].find("-5"), std::string::npos) << p[0];
}

TEST(ScenarioTest, MissingRequiredFields) {
  const auto p = Problems("name: x\n");
  // area, base and agents are required
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], "bad.yaml:1: area: is required");
  EXPECT_EQ(p[1], "bad.yaml:1: base_enu_m: is required");
  EXPECT_EQ(p[2], "bad.yaml:1: agents: is required");
}

TEST(ScenarioTest, EveryProblemIsReportedAtOnce) {
  std::string text = ValidWith("seed: 3", "seed: x");
  text = text.replace(text.find("time_scale: 10"), 14, "time_scale: 0");
  text = text.replace(text.find("id: 2,"), 6, "id: 1,");
  EXPECT_EQ(Problems(text).size(), 3u);
}

TEST(ScenarioTest, InvertedAreaBounds) {
  const auto p = Problems(ValidWith("x_max_m: 100", "x_max_m: -5"));
  ASSERT_GE(p.size(), 1u);
  EXPECT_EQ(p[0], "bad.yaml:4: area.x_max_m: must be greater than x_min_m (got -5)");
}

TEST(ScenarioTest, AgentIdAboveParticipantRange) {
  const auto p = Problems(ValidWith("id: 2,", "id: 120,"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "bad.yaml:8: agents[1].id: must be in [1, 100] (got 120)");
}

TEST(ScenarioTest, SyntaxErrorHasALine) {
  const auto p = Problems("name: x\nagents: [\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rfind("bad.yaml:", 0), 0u);
  EXPECT_NE(p[0].find("(syntax)"), std::string::npos) << p[0];
}

TEST(ScenarioTest, EmptyDocument) {
  const auto p = Problems("");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "bad.yaml:1: (document): is empty");
}

TEST(ScenarioTest, UnreadableFile) {
  try {
    LoadScenarioFile("/nonexistent/x.yaml");
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0], "/nonexistent/x.yaml:0: (file): cannot be read");
  }
}

TEST(ScenarioTest, PolygonAreaIsOrientedCounterClockwise) {
  const std::string text =
      ValidWith("area: {x_min_m: 0, y_min_m: 0, x_max_m: 100, y_max_m: 200}",
                "area: {polygon_enu_m: [[0, 0], [0, 200], [100, 200], [100, 0]]}");
  const Scenario s = ParseScenario(text, "poly.yaml");
  ASSERT_EQ(s.area_W.size(), 4u);
  double twice = 0;
  for (size_t i = 0; i < 4; ++i) {
    const auto& a = s.area_W[i];
    const auto& b = s.area_W[(i + 1) % 4];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  EXPECT_GT(twice, 0.0);
  EXPECT_DOUBLE_EQ(s.AreaSize(), 20000.0);
}

TEST(ScenarioTest, WindGustsAndTerrainAreRead) {
  const std::string text = kValid +
                           "wind: {speed_20ft_m_s: 4, turbulence: true, gusts: "
                           "[{start_s: 20, duration_s: 5, amplitude_m_s: 1}]}\n"
                           "terrain: {peaks: [{center_enu_m: [50, 50], height_m: 100, "
                           "width_x_m: 30, width_y_m: 40}]}\n"
                           "obstacles: [{kind: cylinder, center_enu_m: [50, 35], radius_m: 10, "
                           "height_m: 30}]\n";
  const Scenario s = ParseScenario(text, "w.yaml");
  EXPECT_TRUE(s.wind.turbulence);
  ASSERT_EQ(s.wind.gusts.size(), 1u);
  EXPECT_DOUBLE_EQ(s.wind.gusts[0].duration_s, 5.0);
  ASSERT_EQ(s.terrain.size(), 1u);
  EXPECT_DOUBLE_EQ(s.terrain[0].width_y_m, 40.0);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(s.obstacles[0].radius_m, 10.0);
}

TEST(ScenarioTest, CylinderWithoutRadius) {
  const std::string text =
      kValid + "obstacles: [{kind: cylinder, center_enu_m: [50, 35], height_m: 30}]\n";
  const auto p = Problems(text);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "bad.yaml:9: obstacles[0].radius_m: is required");
}

TEST(ScenarioTest, EveryKnownAirframeExists) {
  for (const auto& name : KnownAirframes()) {
    physics::Airframe a;
    EXPECT_TRUE(physics::AirframeByName(name, &a)) << name;
    std::string error;
    EXPECT_TRUE(a.IsValid(&error)) << error;
  }
}

TEST(PolygonTest, ContainsInteriorAndBorderNotOutside) {
  const std::vector<Eigen::Vector2d> sq = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_TRUE(PolygonContains(sq, {5, 5}));
  EXPECT_TRUE(PolygonContains(sq, {0, 5}));
  EXPECT_TRUE(PolygonContains(sq, {10, 10}));
  EXPECT_FALSE(PolygonContains(sq, {10.001, 5}));
  EXPECT_FALSE(PolygonContains(sq, {-1, -1}));
}

// Joins `n` agent lines with ids from 1.
std::string Agents(int n) {
  std::string out = "agents:\n";
  for (int k = 1; k <= n; ++k) {
    out += "  - {id: " + std::to_string(k) + ", role: search, start_enu_m: [10, 10, 0]}\n";
  }
  return out;
}

TEST(ScenarioTest, AKeyGivenTwiceIsAProblemNotASilentFirstValue) {
  const auto p = Problems(ValidWith("seed: 3\n", "seed: 3\nseed: 4\n"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "bad.yaml:3: seed: is given twice (first at line 2) (got 'seed')");
  // In a nested mapping too
  const auto q = Problems(ValidWith("{id: 1, role: search,", "{id: 1, id: 3, role: search,"));
  ASSERT_EQ(q.size(), 1u);
  EXPECT_NE(q[0].find("agents[0].id: is given twice"), std::string::npos) << q[0];
}

TEST(ScenarioTest, ASelfIntersectingAreaIsRefused) {
  // A bow tie: edges 0 and 2 cross
  const auto p =
      Problems(ValidWith("area: {x_min_m: 0, y_min_m: 0, x_max_m: 100, y_max_m: 200}",
                         "area: {polygon_enu_m: [[0, 0], [100, 200], [100, 0], [0, 200]]}"));
  ASSERT_FALSE(p.empty());
  EXPECT_NE(p[0].find("area.polygon_enu_m: edges 0 and 2 cross"), std::string::npos) << p[0];
  // A concave L is simple, and loads
  EXPECT_TRUE(Problems(ValidWith("area: {x_min_m: 0, y_min_m: 0, x_max_m: 100, y_max_m: 200}",
                                 "area: {polygon_enu_m: [[0, 0], [100, 0], [100, 100], [60, "
                                 "100], [60, 200], [0, 200]]}"))
                  .empty());
}

TEST(ScenarioTest, SizesBeyondTheDocumentedLimitsAreOneProblemEach) {
  // 65 536 agents: one line, not one per agent
  std::string many = kValid.substr(0, kValid.find("agents:"));
  auto p = Problems(many + Agents(65536));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "bad.yaml:7: agents: lists more than 100 agents (got 65536)");
  // A 300-vertex area
  std::string poly = "area: {polygon_enu_m: [";
  for (int k = 0; k < 300; ++k) {
    const double a = 2 * M_PI * k / 300;
    poly += (k ? ", [" : "[") + std::to_string(50 + 40 * std::cos(a)) + ", " +
            std::to_string(100 + 90 * std::sin(a)) + "]";
  }
  poly += "]}";
  p = Problems(ValidWith("area: {x_min_m: 0, y_min_m: 0, x_max_m: 100, y_max_m: 200}", poly));
  ASSERT_FALSE(p.empty());
  EXPECT_NE(p[0].find("area.polygon_enu_m: has more than 256 vertices"), std::string::npos);
  // 1001 survivors
  std::string survivors = "survivors:\n";
  for (int k = 1; k <= 1001; ++k) {
    survivors += "  - {id: " + std::to_string(k) + ", position_enu_m: [50, 50]}\n";
  }
  p = Problems(ValidWith("agents:", survivors + "agents:"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("survivors: lists more than 1000 survivors (got 1001)"), std::string::npos);
}

TEST(ScenarioTest, AFileWithManyProblemsListsTheFirstFiftyAndACount) {
  // 80 agents, each with an unknown role
  std::string bad = kValid.substr(0, kValid.find("agents:")) + "agents:\n";
  for (int k = 1; k <= 80; ++k) {
    bad += "  - {id: " + std::to_string(k) + ", role: pilot, start_enu_m: [10, 10, 0]}\n";
  }
  const auto p = Problems(bad);
  ASSERT_EQ(p.size(), 51u);
  EXPECT_EQ(p.back(), "bad.yaml: ... and 30 more problem(s)");
}

TEST(ScenarioTest, ADirectoryIsNamedAsOne) {
  try {
    LoadScenarioFile(SWARM_SOURCE_DIR);
    FAIL() << "a directory loaded";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_NE(e.problems()[0].find(": (file): is a directory, not a scenario file"),
              std::string::npos)
        << e.problems()[0];
  }
}

}  // namespace
}  // namespace swarm::mission
