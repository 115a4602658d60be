// The ways one agent flies between places: see routes.hpp.
#include "swarm/brain/routes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace swarm::brain {

using types::AgentId;
using types::Mode;

int LayerRank(const mission::Scenario& scenario, AgentId id) {
  const types::Role lower = scenario.rescue_height_m < scenario.search_height_m
                                ? types::Role::kRescue
                                : types::Role::kSearch;
  const types::Role* role = nullptr;
  for (const auto& a : scenario.agents) {
    if (a.id == id) role = &a.role;
  }
  if (role == nullptr) return 0;
  int rank = 0;
  for (const auto& a : scenario.agents) {
    if (a.id == id) break;
    if (a.role == *role) ++rank;
  }
  if (*role == lower) return rank;
  int band = 0;  // the lower role's agents
  for (const auto& a : scenario.agents) band += a.role == lower ? 1 : 0;
  return band + rank;
}

bool RouteParams::IsValid(std::string* error) const {
  const std::pair<const char*, double> positive[] = {{"cruise_speed_m_s", cruise_speed_m_s},
                                                     {"climb_rate_m_s", climb_rate_m_s},
                                                     {"descent_rate_m_s", descent_rate_m_s},
                                                     {"terrain_step_m", terrain_step_m},
                                                     {"layer_spacing_m", layer_spacing_m}};
  for (const auto& [field, v] : positive) {
    if (v > 0.0 && std::isfinite(v)) continue;
    if (error) *error = std::string(field) + " must be positive (got " + std::to_string(v) + ")";
    return false;
  }
  const std::pair<const char*, double> non_negative[] = {
      {"terrain_window_m", terrain_window_m},
      {"transit_clearance_m", transit_clearance_m},
      {"delivery_height_m", delivery_height_m},
      {"rescue_clearance_m", rescue_clearance_m},
      {"approach_m", approach_m}};
  for (const auto& [field, v] : non_negative) {
    if (v >= 0.0 && std::isfinite(v)) continue;
    if (error) {
      *error = std::string(field) + " must be non-negative (got " + std::to_string(v) + ")";
    }
    return false;
  }
  return true;
}

namespace {

const mission::AgentSpec& SpecIn(const mission::Scenario& s, AgentId id) {
  const auto* spec = s.FindAgent(id);
  if (spec == nullptr) {
    throw std::invalid_argument("agent " + std::to_string(id) + " not in the scenario");
  }
  return *spec;
}

const RouteParams& Valid(const RouteParams& p) {
  std::string error;
  if (!p.IsValid(&error)) throw std::invalid_argument("routes: " + error);
  return p;
}

}  // namespace

Routes::Routes(const mission::Scenario& scenario, AgentId self, const RouteParams& params)
    : params_(Valid(params)),
      spec_(SpecIn(scenario, self)),
      terrain_(scenario.terrain),
      search_height_m_(scenario.search_height_m),
      rescue_height_m_(scenario.rescue_height_m),
      fixed_rescue_level_(scenario.rescue_fixed_level),
      layer_m_(LayerRank(scenario, self) * params.layer_spacing_m),
      lattice_(ComputeLattice(scenario)),
      approach_W_(ComputeApproachPoint(scenario)) {}

LevelLattice Routes::ComputeLattice(const mission::Scenario& scenario) const {
  double ground = -1e18;
  for (const auto& a : scenario.agents) {
    ground = std::max(ground, terrain_.Height(a.start_W.head<2>()));
  }
  // Ranks are unique among all agents: over a stack of every layer, levels a layer apart.
  const auto stack = static_cast<double>(std::max<std::size_t>(1, scenario.agents.size()));
  return {ground + search_height_m_ + layer_m_, stack * params_.layer_spacing_m};
}

Eigen::Vector2d Routes::ComputeApproachPoint(const mission::Scenario& scenario) const {
  // Every agent comes home over a point `approach_m` beyond the bases' line on the side of the
  // area, then straight to its own base at its own level, and only then descends. The line's
  // side is across its principal axis (a row of bases: across the row), so the approaches are
  // parallel and no one's homeward transit overflies another's base while it descends through
  // the layers there. (Taken along the way from the bases to the area, a row lying that way
  // had every approach on one point and each agent flew home along the row, over the others'
  // bases: two passed 0.45 m apart.)
  const Eigen::Vector2d home = spec_.start_W.head<2>();
  if (scenario.agents.size() < 2) return home;
  Eigen::Vector2d bases = Eigen::Vector2d::Zero(), area = Eigen::Vector2d::Zero();
  for (const auto& a : scenario.agents) bases += a.start_W.head<2>();
  bases /= static_cast<double>(scenario.agents.size());
  for (const auto& v : scenario.area_W) area += v;
  area /= static_cast<double>(std::max<std::size_t>(1, scenario.area_W.size()));
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  for (const auto& a : scenario.agents) {
    const Eigen::Vector2d d = a.start_W.head<2>() - bases;
    spread += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> axes(spread);
  const Eigen::Vector2d towards = area - bases;
  Eigen::Vector2d n = towards.norm() > 1.0 ? towards.normalized() : Eigen::Vector2d::UnitY();
  // Bases spread along a line (a row, or a field longer than wide): across it.
  if (axes.eigenvalues()(1) > 4.0 * axes.eigenvalues()(0) + 1.0) {
    const Eigen::Vector2d across = axes.eigenvectors().col(0);
    n = across.dot(towards) >= 0.0 ? across : Eigen::Vector2d(-across);
  }
  double furthest = -1e18;
  for (const auto& a : scenario.agents) furthest = std::max(furthest, a.start_W.head<2>().dot(n));
  return home + (furthest - home.dot(n) + params_.approach_m) * n;
}

// The search level at p: the search height above the highest ground nearby.
double Routes::SearchLevel(const Eigen::Vector2d& p) const {
  double top = terrain_.Height(p);
  const double r = params_.terrain_window_m;
  for (int k = 0; k < 8; ++k) {
    const double a = k * M_PI / 4.0;
    top = std::max(top, terrain_.Height(p + r * Eigen::Vector2d(std::cos(a), std::sin(a))));
  }
  return top + search_height_m_ + layer_m_;
}

double Routes::SlotLevel(const Eigen::Vector2d& from, const Eigen::Vector2d& slot) const {
  return std::max(SearchLevel(slot),
                  MaxTerrainAlong(terrain_, from, slot, 5.0) + search_height_m_ + layer_m_);
}

// Fixed: the scenario's level, raised where the terrain asks. By the terrain: the lowest level of
// the departure lattice, extended below its offset, a layer above the delivery height over the
// highest ground on the way; on the lattice, so it differs by a layer from every other agent's.
double Routes::RescueLevel(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double ground = MaxTerrainAlong(terrain_, a, b, 5.0);
  if (fixed_rescue_level_) {
    return std::max(rescue_height_m_, ground + params_.rescue_clearance_m) + layer_m_;
  }
  const double floor = ground + std::max(params_.rescue_clearance_m,
                                         params_.delivery_height_m + params_.layer_spacing_m);
  return AtOrAbove(lattice_, floor);
}

std::vector<Leg> Routes::Transit(const Eigen::Vector3d& from,
                                 const Eigen::Vector3d& to,
                                 Mode mode) const {
  return TransitLegs(terrain_, from, to, params_.transit_clearance_m, params_.cruise_speed_m_s,
                     params_.climb_rate_m_s, mode, lattice_);
}

// A track flown at the search level: transit to its first point, then every leg re-sampled so
// the reference keeps the search height above the terrain.
std::vector<Leg> Routes::Track(const planning::Path& track,
                               const Eigen::Vector3d& from,
                               bool flown) const {
  std::vector<Leg> legs;
  if (track.empty()) return legs;
  auto level = [&](const Eigen::Vector2d& p) { return SearchLevel(p); };
  legs =
      Transit(from, Eigen::Vector3d(track[0].x(), track[0].y(), level(track[0])), Mode::kTransit);
  if (!flown && !legs.empty()) legs.front().mode = Mode::kTakeoff;
  for (size_t i = 1; i < track.size(); ++i) {
    const Eigen::Vector2d a = track[i - 1], b = track[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / params_.terrain_step_m)));
    for (int k = 1; k <= n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      legs.push_back(
          {Eigen::Vector3d(p.x(), p.y(), level(p)), params_.cruise_speed_m_s, Mode::kSearch});
    }
  }
  if (track.size() == 1) legs.back().mode = Mode::kSearch;
  return legs;
}

// Whether the straight line from (a, level) down to (b, drop) keeps rescue_clearance_m above
// the ground, sampled every 5 m.
bool Routes::GlideClears(const Eigen::Vector2d& a,
                         double level,
                         const Eigen::Vector2d& b,
                         double drop) const {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 5.0)));
  for (int k = 0; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    const double z = level + (drop - level) * f;
    if (z - terrain_.Height(a + (b - a) * f) < params_.rescue_clearance_m) return false;
  }
  return true;
}

// Up to the rescue level where it is, across, and down over the collection. At a level by the
// terrain, on a glide at the descent rate as it approaches where the glide clears the ground
// under it by rescue_clearance_m; else (and at the fixed level, as the thesis flies it)
// straight down at the end.
std::vector<Leg> Routes::Rescue(const types::RescueTask& task,
                                const Eigen::Vector3d& from,
                                bool flown) const {
  const Eigen::Vector2d to = task.center_W;
  const double level = RescueLevel(from.head<2>(), to);
  const double drop = terrain_.Height(to) + params_.delivery_height_m;
  std::vector<Leg> legs;
  legs.push_back({Eigen::Vector3d(from.x(), from.y(), level), params_.climb_rate_m_s,
                  flown ? Mode::kRescue : Mode::kTakeoff});
  const double d = (to - from.head<2>()).norm();
  const double glide = (level - drop) * params_.cruise_speed_m_s / params_.descent_rate_m_s;
  const Eigen::Vector2d start = d > glide && d > 1e-9
                                    ? Eigen::Vector2d(to + (from.head<2>() - to) * (glide / d))
                                    : Eigen::Vector2d(from.head<2>());
  const bool glides = !fixed_rescue_level_ && level > drop && GlideClears(start, level, to, drop);
  if (!glides) {
    legs.push_back(
        {Eigen::Vector3d(to.x(), to.y(), level), params_.cruise_speed_m_s, Mode::kRescue});
    legs.push_back(
        {Eigen::Vector3d(to.x(), to.y(), drop), params_.descent_rate_m_s, Mode::kRescue});
    return legs;
  }
  if ((start - from.head<2>()).norm() > 1e-6) {
    legs.push_back(
        {Eigen::Vector3d(start.x(), start.y(), level), params_.cruise_speed_m_s, Mode::kRescue});
  }
  // A glide shorter than the full one (the collection is near) is steeper: flown slower, so
  // that it comes down no faster than the descent rate.
  const Eigen::Vector3d end(to.x(), to.y(), drop);
  const double length = (end - legs.back().to_W).norm();
  legs.push_back(
      {end, std::min(params_.cruise_speed_m_s, params_.descent_rate_m_s * length / (level - drop)),
       Mode::kRescue});
  return legs;
}

std::vector<Leg> Routes::Home(const Eigen::Vector3d& from) const {
  const Eigen::Vector2d home = spec_.start_W.head<2>();
  const Eigen::Vector2d approach = approach_W_;
  const double ground = terrain_.Height(home);
  // Searchers come home on their own layer over one level for all, the search height above
  // the highest base, or a whole stack of layers up at a time where the terrain on the way
  // needs it: from the level they were at, or the terrain's own, two searchers over uneven
  // ground came home at one height.
  // Rescuers too, since coming home at the level of their flight out they crossed the row of
  // bases under searchers coming down onto theirs (4.5 m, fuzz seeds 74 and 269).
  const double stack =
      OnLattice(lattice_, std::max({lattice_.offset_m,
                                    MaxTerrainAlong(terrain_, from.head<2>(), approach, 5.0) +
                                        params_.transit_clearance_m + layer_m_,
                                    MaxTerrainAlong(terrain_, approach, home, 5.0) +
                                        params_.transit_clearance_m + layer_m_}));
  const double level =
      spec_.role == types::Role::kRescue
          ? std::max({stack, RescueLevel(from.head<2>(), approach), RescueLevel(approach, home)})
          : stack;
  // Straight up or down to that level first, then across on it: coming down on the way from
  // a higher transit, agents descended through each other's levels (two 2.6 m apart).
  std::vector<Leg> legs;
  if (std::abs(from.z() - level) > 0.5) {
    legs.push_back({Eigen::Vector3d(from.x(), from.y(), level),
                    from.z() < level ? params_.climb_rate_m_s : params_.descent_rate_m_s,
                    Mode::kReturnToBase});
  }
  legs.push_back({Eigen::Vector3d(approach.x(), approach.y(), level), params_.cruise_speed_m_s,
                  Mode::kReturnToBase});
  legs.push_back(
      {Eigen::Vector3d(home.x(), home.y(), level), params_.cruise_speed_m_s, Mode::kReturnToBase});
  legs.push_back({Eigen::Vector3d(home.x(), home.y(), ground + 3.0), params_.descent_rate_m_s,
                  Mode::kReturnToBase});
  return legs;
}

}  // namespace swarm::brain
