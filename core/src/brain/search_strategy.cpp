// The search strategies' factory, and distributed search's first allocation.
#include "swarm/brain/search_strategy.hpp"

#include <algorithm>
#include <cmath>

#include "swarm/brain/hybrid_search.hpp"
#include "swarm/brain/squadron_search.hpp"
#include "swarm/coordination/allocation.hpp"
#include "swarm/planning/partition.hpp"

namespace swarm::brain {
namespace {

// The first allocation (version 0) needs no leader: every agent computes it from the scenario.
// Strips are transit-aware from the searchers' starts, so the agents finish together.
types::Allocation TransitAwareAllocation(const mission::Scenario& s,
                                         const planning::CoverageGrid& grid,
                                         double spacing_m,
                                         double speed_m_s) {
  types::Allocation a;
  std::vector<const mission::AgentSpec*> searchers;
  for (const auto& spec : s.agents) {
    if (spec.role == types::Role::kSearch) searchers.push_back(&spec);
  }
  std::sort(searchers.begin(), searchers.end(),
            [](const auto* x, const auto* y) { return x->id < y->id; });
  if (searchers.empty()) return a;
  const auto [lo, hi] = planning::Bounds(s.area_W);
  const bool rectangle =
      s.area_W.size() == 4 &&
      std::abs(planning::Area(s.area_W) - (hi - lo).prod()) < 1e-6 * (hi - lo).prod();
  if (!rectangle) {
    std::vector<coordination::SearcherStatus> st;
    for (const auto* sp : searchers) st.push_back({sp->id, true, 1.0, sp->start_W.head<2>()});
    return coordination::ComputeAllocation(grid, st, types::kNoAgent, 0, 0,
                                           types::SearchPattern::kParallelTrack, 0.0);
  }
  std::vector<Eigen::Vector2d> starts;
  for (const auto* sp : searchers) starts.push_back(sp->start_W.head<2>());
  const auto strips = planning::TransitAwareStrips(s.area_W, starts, spacing_m, speed_m_s);
  for (size_t k = 0; k < searchers.size(); ++k) {
    if (planning::Area(strips[k].area_W) < 1e-6) continue;
    types::AreaAssignment as;
    as.agent_id = searchers[k]->id;
    as.pattern = types::SearchPattern::kParallelTrack;
    types::Region r;
    // A strip edge exactly through cell centres would give those cells two owners: nudge it.
    for (Eigen::Vector2d v : strips[k].area_W) {
      for (int axis = 0; axis < 2; ++axis) {
        const double u = (v[axis] - grid.origin_W()[axis]) / grid.cell_m() - 0.5;
        if (std::abs(u - std::round(u)) < 1e-9) v[axis] += 1e-6;
      }
      r.vertices_W.push_back(v);
    }
    as.regions.push_back(r);
    a.assignments.push_back(as);
  }
  return a;
}

}  // namespace

DistributedSearch::DistributedSearch(const StrategyInputs& in)
    : initial_(TransitAwareAllocation(
          *in.scenario, *in.grid, in.spacing_m, in.params->cruise_speed_m_s)) {}

std::unique_ptr<SearchStrategy> MakeSearchStrategy(const StrategyInputs& in) {
  switch (in.scenario->strategy) {
    case mission::Strategy::kSquadronCentralised:
      return std::make_unique<SquadronSearch>(in, true);
    case mission::Strategy::kSquadronDecentralised:
      return std::make_unique<SquadronSearch>(in, false);
    case mission::Strategy::kHybrid:
      if (auto hybrid = HybridSearch::Build(in)) {
        return std::make_unique<HybridSearch>(std::move(*hybrid));
      }
      break;
    case mission::Strategy::kDistributed:
      break;
  }
  return std::make_unique<DistributedSearch>(in);
}

}  // namespace swarm::brain
