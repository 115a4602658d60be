// Hybrid search: Voronoi cells of the meeting points, an expanding square from each datum.
#include "swarm/brain/hybrid_search.hpp"

#include "swarm/planning/partition.hpp"
#include "swarm/planning/patterns.hpp"

namespace swarm::brain {

std::optional<HybridSearch> HybridSearch::Build(const StrategyInputs& in) {
  const mission::Scenario& sc = *in.scenario;
  std::vector<const mission::AgentSpec*> searchers;
  for (const auto& a : sc.agents) {
    if (a.role == types::Role::kSearch) searchers.push_back(&a);
  }
  const auto& mp = sc.meeting_points_W;
  if (searchers.empty() || mp.size() < searchers.size()) return std::nullopt;
  // Searcher k (in the scenario's order) meets at meeting point k. The sites are nudged off the
  // grid so that no cell centre lies on a cell boundary (it would have two owners).
  std::vector<Eigen::Vector2d> sites;
  for (size_t k = 0; k < searchers.size(); ++k) {
    const double nudge = static_cast<double>(k + 1);
    sites.push_back(mp[k] + Eigen::Vector2d(1.3e-3 * nudge, 0.7e-3 * nudge));
  }
  const auto cells = planning::VoronoiCells(sc.area_W, sites);
  HybridSearch h;
  h.spacing_m_ = in.spacing_m;
  for (size_t k = 0; k < searchers.size(); ++k) {
    if (cells[k].empty()) continue;
    types::AreaAssignment as;
    as.agent_id = searchers[k]->id;
    as.pattern = types::SearchPattern::kExpandingSquare;
    as.regions.push_back({cells[k]});
    h.initial_.assignments.push_back(as);
    if (searchers[k]->id != in.self) continue;
    h.own_cell_ = true;
    h.region_ = as.regions.front();
    h.datum_W_ = mp[k];
    // A mountain in the cell: the square expands from its peak and the agent keeps the
    // search height above its slopes (a contour search of the mountain).
    for (const auto& peak : sc.terrain) {
      if (peak.height_m > 0.5 * sc.search_height_m && planning::Contains(cells[k], peak.center_W)) {
        h.datum_W_ = peak.center_W;
      }
    }
  }
  if (h.initial_.assignments.empty()) return std::nullopt;
  return h;
}

planning::Path HybridSearch::OwnTrack(const types::Region& r) {
  if (!own_cell_ || flown_ || !(r == region_)) return {};
  flown_ = true;
  return planning::ExpandingSquareWithin(region_.vertices_W, datum_W_, spacing_m_, 0.0);
}

}  // namespace swarm::brain
