// Scenarios and checks shared by the search strategies' tests: one area, four searchers and a
// rescuer, any strategy, built in code.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "swarm/brain/search_strategy.hpp"
#include "swarm/coordination/allocation.hpp"
#include "swarm/mission/scenario.hpp"

namespace swarm::brain::testing {

// Four searchers and a rescuer south of a 600 x 400 m area, the given strategy; a 100 m
// mountain in the north-east quarter.
inline mission::Scenario Area(const std::string& strategy, int meeting_points = 4) {
  std::string mp = "meeting_points_enu_m: [";
  const char* points[] = {"[150, 100]", "[450, 100]", "[150, 300]", "[450, 300]"};
  for (int k = 0; k < meeting_points; ++k) mp += std::string(k ? ", " : "") + points[k];
  mp += "]\n";
  return mission::ParseScenario(R"(
name: strategy
strategy: )" + strategy + R"(
area: {polygon_enu_m: [[0, 0], [600, 0], [600, 400], [0, 400]]}
base_enu_m: [300, -30]
search_height_m: 60
terrain:
  peaks:
    - {center_enu_m: [450, 300], height_m: 100, width_x_m: 80, width_y_m: 80}
)" + (meeting_points > 0 ? mp : std::string()) +
                                    R"(agents:
  - {id: 1, role: search, start_enu_m: [270, -30, 0]}
  - {id: 2, role: search, start_enu_m: [285, -30, 0]}
  - {id: 3, role: search, start_enu_m: [300, -30, 0]}
  - {id: 4, role: search, start_enu_m: [315, -30, 0]}
  - {id: 5, role: rescue, start_enu_m: [330, -30, 0]}
)",
                                "strategy.yaml");
}

struct Built {
  mission::Scenario scenario;
  planning::CoverageGrid grid;
  BrainParams params;
  StrategyInputs in;
  Built(mission::Scenario sc, types::AgentId self)
      : scenario(std::move(sc)), grid(scenario.area_W, scenario.coverage_cell_m) {
    in.scenario = &scenario;
    in.self = self;
    in.grid = &grid;
    in.spacing_m = (1.0 - params.sweep_overlap) * params.camera.SweepWidth(60.0);
    in.params = &params;
  }
};

// Every area cell has exactly one owner, a searcher.
inline void ExpectEveryCellOwnedOnce(const types::Allocation& a,
                                     const planning::CoverageGrid& grid) {
  const auto owner = coordination::OwnerMap(a, grid);
  for (int c : grid.AreaCells()) {
    EXPECT_NE(owner[static_cast<size_t>(c)], types::kNoAgent) << "cell " << c;
    EXPECT_NE(owner[static_cast<size_t>(c)], 5u) << "a rescuer owns no cells";
  }
}

}  // namespace swarm::brain::testing
