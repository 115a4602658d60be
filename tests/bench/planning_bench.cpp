// Cost of planning a search: partition of 1 km^2 among 10 agents with a parallel track each,
// the coverage grid those tracks sweep, a re-allocation, and a sweep of the cells left.
//   build/bin/swarm_bench_planning --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "swarm/coordination/allocation.hpp"
#include "swarm/planning/cell_sweep.hpp"
#include "swarm/planning/coverage.hpp"
#include "swarm/planning/partition.hpp"
#include "swarm/planning/patterns.hpp"
#include "swarm/planning/rescue.hpp"

namespace swarm::planning {
namespace {

void BM_PlanTenAgents(benchmark::State& state) {
  const Polygon area = Rectangle({0, 0}, {1000, 1000});
  const std::vector<Eigen::Vector2d> starts(10, Eigen::Vector2d(500, 0));
  for (auto _ : state) {
    const auto strips = TransitAwareStrips(area, starts, 100.0, 10.0);
    std::vector<Path> paths;
    for (const auto& s : strips) paths.push_back(ParallelTrack(s.area_W, 100.0, {500, 0}));
    benchmark::DoNotOptimize(paths);
  }
  state.SetLabel("transit-aware strips + parallel tracks, 10 agents, 1 km^2, S = 100 m");
}
BENCHMARK(BM_PlanTenAgents)->Unit(benchmark::kMillisecond);

void BM_CoverageOfATrack(benchmark::State& state) {
  const Polygon area = Rectangle({0, 0}, {1000, 1000});
  const Path p = ParallelTrack(area, 100.0, {0, 0});
  for (auto _ : state) {
    CoverageGrid g(area, 10.0);
    for (size_t i = 1; i < p.size(); ++i) {
      const double len = (p[i] - p[i - 1]).norm();
      for (double s = 0.0; s <= len; s += 25.0) {
        const Eigen::Vector2d c = p[i - 1] + (p[i] - p[i - 1]) * (s / len);
        g.RecordLook(Rectangle(c - Eigen::Vector2d(50, 50), c + Eigen::Vector2d(50, 50)), 1.0);
      }
    }
    benchmark::DoNotOptimize(g.CoveredFraction());
  }
  state.SetLabel("10 km of track, a look every 25 m, 10 m cells");
}
BENCHMARK(BM_CoverageOfATrack)->Unit(benchmark::kMillisecond);

// Re-allocation after a failure: half of 1 km^2 swept, the rest cut among 9 survivors.
void BM_Reallocation(benchmark::State& state) {
  CoverageGrid grid(Rectangle({0, 0}, {1000, 1000}), 10.0);
  grid.RecordLook(Rectangle({0, 0}, {1000, 500}), 1.0);
  std::vector<coordination::SearcherStatus> roster;
  for (int i = 1; i <= 10; ++i) {
    roster.push_back({static_cast<types::AgentId>(i), i != 2, 1.0 - 0.05 * i, {100.0 * i, 0}});
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(coordination::ComputeAllocation(
        grid, roster, 1, 2, 7, types::SearchPattern::kParallelTrack, 300.0));
  }
  state.SetLabel("1 km^2, 10 m cells, 5000 uncovered, 9 searchers");
}
BENCHMARK(BM_Reallocation)->Unit(benchmark::kMicrosecond);

// A sweep of the cells a square pattern left in 1 km^2: a frame 80 m wide around the square
// (2944 cells of 10 m), as a searcher plans it and a leader weighs a share by it.
void BM_SweepCellsOfAFrame(benchmark::State& state) {
  std::vector<Eigen::Vector2d> cells;
  for (int r = 0; r < 100; ++r) {
    for (int c = 0; c < 100; ++c) {
      const Eigen::Vector2d p((c + 0.5) * 10.0, (r + 0.5) * 10.0);
      if (p.x() < 80 || p.x() > 920 || p.y() < 80 || p.y() > 920) cells.push_back(p);
    }
  }
  CellSweepParams params;
  params.cell_m = 10.0;
  params.spacing_m = 109.7;
  params.sweep_width_m = 115.5;
  params.merge_gap_m = 109.7;
  params.turn_cost_m = 89.0;
  for (auto _ : state) {
    const Path p = SweepCells(cells, params, {500, 0});
    benchmark::DoNotOptimize(SweepFlightM(p, {500, 0}, params.turn_cost_m));
  }
  state.SetLabel(std::to_string(cells.size()) + " cells, a frame 80 m wide in 1 km^2");
}
BENCHMARK(BM_SweepCellsOfAFrame)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace swarm::planning

BENCHMARK_MAIN();
