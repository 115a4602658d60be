// Random valid scenarios for fuzzing the mission.
#include "swarm/mission/generator.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "swarm/mission/scenario.hpp"
#include "swarm/physics/airframe.hpp"
#include "swarm/physics/wind.hpp"
#include "swarm/planning/geometry.hpp"
#include "swarm/planning/sensor.hpp"

namespace swarm::mission {
namespace {

using Rng = std::mt19937_64;
using Polygon = std::vector<Eigen::Vector2d>;

double Uniform(Rng* rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(*rng);
}

int Int(Rng* rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(*rng); }

bool Chance(Rng* rng, double p) { return Uniform(rng, 0.0, 1.0) < p; }

// An area the swarm can search on one battery each: what a searcher sweeps at cruise speed
// in the flight left after the way out and back (from a base up to 800 m beyond the area, see
// BaseFor) and the climbs, with 30 % of the pack kept for the landing charge, the reserve and
// the wind, divided by how much longer than that bound the strategy takes (docs/benchmarks.md:
// distributed 1.18-1.19 x, squadron 1.41-1.74 x, the case study's hybrid 3.04 x).
constexpr double kCruiseMS = 10.0;      // brain::BrainParams::cruise_speed_m_s
constexpr double kClimbMS = 5.0;        // brain::BrainParams::climb_rate_m_s
constexpr double kSweepOverlap = 0.05;  // brain::BrainParams::sweep_overlap
constexpr double kUsableFraction = 0.7;
constexpr double kBoundRatio[] = {1.25, 1.8, 1.8, 3.1};  // in kStrategies' order
// The strongest wind at 20 ft a swarm without a crew at its base is sent into: one pack each,
// sized in still air, did not sweep the area into 6.6-8.4 m/s (fuzz seeds 65, 220, 310, 540).
constexpr double kOnePackWindMS = 4.0;
// And on one pack each, a quarter more time than the strategy's bound ratio: the last cells are
// handed to whoever is left when everyone is low, and sized to the ratio alone, hybrid searches
// came home with 99.8-99.97 % swept (fuzz seeds 1850, 2530, 3595, 3965).
constexpr double kOnePackMargin = 1.25;

double SweepableArea(const physics::Airframe& airframe,
                     int searchers,
                     double height_m,
                     double bound_ratio,
                     double area_m2) {
  const double flight_s = kUsableFraction * physics::HoverEnduranceS(airframe);
  const double rate_m2_s =
      kCruiseMS * (1.0 - kSweepOverlap) * planning::CameraParams{}.SweepWidth(height_m);
  for (int k = 0; k < 8; ++k) {  // the way out grows with the area: settle on both
    const double way_m = 800.0 + std::sqrt(area_m2);
    const double sweep_s =
        std::max(60.0, flight_s - 2.0 * way_m / kCruiseMS - 2.0 * height_m / kClimbMS);
    area_m2 = std::min(area_m2, searchers * sweep_s * rate_m2_s / bound_ratio);
  }
  return area_m2;
}

// The distance from the base to the area's farthest vertex.
double FarthestVertexM(const Polygon& area, const Eigen::Vector2d& base) {
  double far_m = 0.0;
  for (const auto& v : area) far_m = std::max(far_m, (v - base).norm());
  return far_m;
}

// How many rescue flights (a collection each) one battery makes to the area's farthest
// vertex from the base and back, at the rescue level with the climbs and descents, in the
// same usable share of the pack, at most two. A rescuer sent 1.2-1.5 km twice at 180 m came
// home with too little for a third survivor, and the mission could not complete.
int TripsPerBattery(const physics::Airframe& airframe, double far_m, double level_m) {
  constexpr double kDescentMS = 3.0;   // brain::BrainParams::descent_rate_m_s
  constexpr double kDeliveryS = 10.0;  // brain::BrainParams::delivery_time_s
  const double trip_s =
      2.0 * far_m / kCruiseMS + 2.0 * level_m * (1.0 / kClimbMS + 1.0 / kDescentMS) + kDeliveryS;
  const double flight_s = kUsableFraction * physics::HoverEnduranceS(airframe);
  return std::clamp(static_cast<int>(flight_s / trip_s), 0, 2);
}

// The strongest W20 (rounded down to 0.1 m/s) whose mean wind at `height_m` the airframe is
// flown in.
double FlyableW20(const physics::Airframe& airframe, double height_m) {
  physics::WindParams unit;
  unit.speed_20ft_m_s = 1.0;
  const double per_w20 = physics::WindModel(unit, 0).MeanAt(height_m).norm();
  return std::floor(10.0 * physics::FlyableWind(airframe) / per_w20) / 10.0;
}

// The strongest W20 (rounded down to 0.1 m/s) at which a sortie to a point `far_m` away, into
// the mean wind at `height_m` at the airframe's top level airspeed (cruise where the wind
// allows) and back at cruise, takes at most half the usable flight: with packs swapped at the
// base, searchers 2 km from a vertex into 7 m/s turned back each time just short of it (fuzz
// seed 668).
double ReachableW20(const physics::Airframe& airframe, double height_m, double far_m) {
  const double budget_s =
      0.5 * kUsableFraction * physics::HoverEnduranceS(airframe) - far_m / kCruiseMS;
  if (budget_s <= 0.0) return 0.0;
  const double ground_m_s = far_m / budget_s;  // needed into the wind
  if (ground_m_s > kCruiseMS) return 0.0;
  physics::WindParams unit;
  unit.speed_20ft_m_s = 1.0;
  const double per_w20 = physics::WindModel(unit, 0).MeanAt(height_m).norm();
  const double wind_m_s = physics::MaxLevelAirspeed(airframe) - ground_m_s;
  return std::max(0.0, std::floor(10.0 * wind_m_s / per_w20) / 10.0);
}

// A star-shaped polygon around the origin (vertices at increasing angles, so it is simple):
// convex when every radius is the same, concave otherwise; scaled to `area_m2`.
Polygon Area(Rng* rng, int n, bool convex, double area_m2) {
  // Evenly spread angles, each jittered within its own sector: increasing, within one turn.
  const double turn0 = Uniform(rng, 0.0, 2.0 * M_PI);
  std::vector<double> angles;
  for (int k = 0; k < n; ++k) {
    angles.push_back(turn0 + 2.0 * M_PI * (k + Uniform(rng, -0.35, 0.35)) / n);
  }
  Polygon p;
  for (int k = 0; k < n; ++k) {
    const double r = convex ? 1.0 : Uniform(rng, 0.35, 1.0);
    p.emplace_back(r * std::cos(angles[k]), r * std::sin(angles[k]));
  }
  const double scale = std::sqrt(area_m2 / std::max(1e-9, std::abs(planning::Area(p))));
  for (auto& v : p) v = (v * scale).array().round().matrix();  // whole metres
  return p;
}

Eigen::Vector2d InsidePoint(Rng* rng, const Polygon& area) {
  const auto [lo, hi] = planning::Bounds(area);
  for (int tries = 0; tries < 10000; ++tries) {
    const Eigen::Vector2d p(Uniform(rng, lo.x(), hi.x()), Uniform(rng, lo.y(), hi.y()));
    if (planning::Contains(area, p)) return p;
  }
  return area.front();
}

Eigen::Vector2d Centroid(const Polygon& p) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& v : p) c += v;
  return c / static_cast<double>(p.size());
}

// Shrinks `area` about its centroid, where it must, to what one pack each sweeps when the way
// out and back is the farthest a base can be from a vertex (BaseFor: 800 m beyond the box, so
// at most 800 m plus the box's diagonal), not the mean SweepableArea takes: on their first
// packs, searchers from a base 700 m south of a long area came home with 99.9 % swept (fuzz
// seeds 3595, 3965, 3995, 4005).
void FitOnePack(const physics::Airframe& airframe,
                int searchers,
                double height_m,
                double bound_ratio,
                Polygon* area) {
  const double flight_s = kUsableFraction * physics::HoverEnduranceS(airframe);
  const double rate_m2_s =
      kCruiseMS * (1.0 - kSweepOverlap) * planning::CameraParams{}.SweepWidth(height_m);
  for (int k = 0; k < 8; ++k) {  // the way shrinks with the area: settle on both
    const auto [lo, hi] = planning::Bounds(*area);
    const double way_m = 800.0 + (hi - lo).norm();
    const double sweep_s =
        std::max(60.0, flight_s - 2.0 * way_m / kCruiseMS - 2.0 * height_m / kClimbMS);
    const double fits_m2 = searchers * sweep_s * rate_m2_s / (kOnePackMargin * bound_ratio);
    const double area_m2 = std::abs(planning::Area(*area));
    if (area_m2 <= fits_m2) return;
    const double scale = std::sqrt(fits_m2 / area_m2);
    const Eigen::Vector2d c = Centroid(*area);
    for (auto& v : *area) v = (c + scale * (v - c)).array().round().matrix();  // whole metres
  }
}

// Where a survivor lies: anywhere, on an edge (a centimetre inside), on a corner, near a peak.
Eigen::Vector2d SurvivorPoint(Rng* rng,
                              const Polygon& area,
                              const std::vector<Eigen::Vector2d>& peaks) {
  const int kind = Int(rng, 0, 9);
  if (kind <= 4) return InsidePoint(rng, area);
  const size_t i = static_cast<size_t>(Int(rng, 0, static_cast<int>(area.size()) - 1));
  const Eigen::Vector2d a = area[i], b = area[(i + 1) % area.size()];
  Eigen::Vector2d p = a;
  if (kind <= 6) {
    p = a + Uniform(rng, 0.0, 1.0) * (b - a);
  } else if (kind == 9 && !peaks.empty()) {
    p = peaks[static_cast<size_t>(Int(rng, 0, static_cast<int>(peaks.size()) - 1))];
  }
  // Nudged a centimetre towards the inside (further where a centimetre is not enough), so an
  // edge or corner point is in the area however its digits are rounded in the file.
  const Eigen::Vector2d in = (Centroid(area) - p).normalized();
  p += 0.01 * in;
  for (double step = 0.01; step < 1000.0 && !planning::Contains(area, p); step *= 2.0)
    p += step * in;
  return planning::Contains(area, p) ? p : InsidePoint(rng, area);
}

bool TooClose(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& others, double m) {
  return std::any_of(others.begin(), others.end(),
                     [&](const Eigen::Vector2d& q) { return (p - q).norm() < m; });
}

std::string Num(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

std::string Point(const Eigen::Vector2d& p) { return "[" + Num(p.x()) + ", " + Num(p.y()) + "]"; }

// Terrain: up to three peaks inside the area (half the time none), as YAML list items.
std::string PeaksYaml(Rng* rng,
                      const Polygon& area,
                      double max_peak_m,
                      std::vector<Eigen::Vector2d>* peaks) {
  std::ostringstream y;
  if (!Chance(rng, 0.5)) return "";
  const auto [lo, hi] = planning::Bounds(area);
  const int np = Int(rng, 1, 3);
  for (int k = 0; k < np; ++k) {
    const Eigen::Vector2d c = InsidePoint(rng, area);
    peaks->push_back(c);
    const double w = Uniform(rng, 0.05, 0.25) * (hi - lo).maxCoeff();
    y << "    - {center_enu_m: " << Point(c)
      << ", height_m: " << Num(std::round(Uniform(rng, 20.0, max_peak_m)))
      << ", width_x_m: " << Num(std::round(w))
      << ", width_y_m: " << Num(std::round(w * Uniform(rng, 0.6, 1.6))) << "}\n";
  }
  return y.str();
}

// The base inside the area, or beside it (up to 800 m beyond an edge of its box).
Eigen::Vector2d BaseFor(Rng* rng, const Polygon& area) {
  const auto [lo, hi] = planning::Bounds(area);
  Eigen::Vector2d base = InsidePoint(rng, area);
  if (Chance(rng, 0.5)) {
    const double off = Uniform(rng, 50.0, 800.0);
    switch (Int(rng, 0, 3)) {
      case 0:
        base = {Uniform(rng, lo.x(), hi.x()), lo.y() - off};
        break;
      case 1:
        base = {Uniform(rng, lo.x(), hi.x()), hi.y() + off};
        break;
      case 2:
        base = {lo.x() - off, Uniform(rng, lo.y(), hi.y())};
        break;
      default:
        base = {hi.x() + off, Uniform(rng, lo.y(), hi.y())};
        break;
    }
  }
  return base.array().round().matrix();
}

}  // namespace

bool GeneratorParams::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (min_vertices < 3 || max_vertices < min_vertices || max_vertices > 64) {
    return fail("vertices must satisfy 3 <= min <= max <= 64");
  }
  if (!(min_area_km2 > 0.0) || !(max_area_km2 >= min_area_km2) || max_area_km2 > 100.0) {
    return fail("area must satisfy 0 < min <= max <= 100 km2");
  }
  if (min_agents < 1 || max_agents < min_agents || max_agents > 100) {
    return fail("agents must satisfy 1 <= min <= max <= 100");
  }
  if (max_survivors < 0 || max_survivors > 1000) return fail("max_survivors must be in [0, 1000]");
  if (!(max_wind_m_s >= 0.0) || max_wind_m_s > 30.0) return fail("max_wind_m_s must be in [0, 30]");
  if (!(max_peak_m >= 0.0) || max_peak_m > 1000.0) return fail("max_peak_m must be in [0, 1000]");
  return true;
}

// The wind line (nothing in still air): its speed drawn up to `max_m_s`, held under `cap_m_s`.
std::string WindYaml(Rng* rng, double max_m_s, double cap_m_s) {
  const double wind = std::min(std::round(10.0 * max_m_s * Uniform(rng, 0.0, 1.0)) / 10.0, cap_m_s);
  if (wind <= 0.0) return "";
  std::ostringstream y;
  y << "wind: {speed_20ft_m_s: " << Num(wind) << ", from_direction_deg: " << Int(rng, 0, 359)
    << ", turbulence: " << (Chance(rng, 0.5) ? "true" : "false") << "}\n";
  return y.str();
}

// Up to `count` survivors. Two people a metre apart are two reports; two on one point (one
// corner drawn twice) are one, whatever the sensor: each is drawn again until it is at least a
// metre from the rest.
std::string SurvivorsYaml(Rng* rng,
                          const Polygon& area,
                          const std::vector<Eigen::Vector2d>& peaks,
                          int count) {
  std::ostringstream y;
  if (count > 0) y << "survivors:\n";
  std::vector<Eigen::Vector2d> placed;
  for (int k = 0; k < count; ++k) {
    Eigen::Vector2d p = SurvivorPoint(rng, area, peaks);
    for (int tries = 0; tries < 20 && TooClose(p, placed, 1.0); ++tries) {
      p = SurvivorPoint(rng, area, peaks);
    }
    if (TooClose(p, placed, 1.0)) continue;
    placed.push_back(p);
    y << "  - {id: " << placed.size() << ", position_enu_m: " << Point(p) << "}\n";
  }
  return y.str();
}

// Agents in a row at the base, 15 m apart, searchers first.
std::string AgentsYaml(const Eigen::Vector2d& base, int agents, int searchers, bool sar) {
  std::ostringstream y;
  y << "agents:\n";
  for (int k = 0; k < agents; ++k) {
    const Eigen::Vector2d at = base + Eigen::Vector2d(15.0 * (k - agents / 2), 0.0);
    y << "  - {id: " << k + 1 << ", role: " << (k < searchers ? "search" : "rescue")
      << ", start_enu_m: [" << Num(at.x()) << ", " << Num(at.y()) << ", 0]"
      << (sar ? ", airframe: sar_1_5kg" : "") << "}\n";
  }
  return y.str();
}

std::string RandomScenarioYaml(std::uint64_t seed, const GeneratorParams& g) {
  std::string error;
  if (!g.IsValid(&error)) throw std::invalid_argument("scenario generator: " + error);
  Rng rng(seed * 0x9E3779B97F4A7C15ULL + 17);
  const int n = Int(&rng, g.min_vertices, g.max_vertices);
  const int agents = Int(&rng, g.min_agents, g.max_agents);
  const int rescuers = agents >= 2 && Chance(&rng, 0.5) ? Int(&rng, 1, std::max(1, agents / 4)) : 0;
  const int searchers = agents - rescuers;
  const double height_m = std::round(Uniform(&rng, 60.0, 120.0));
  const bool sar = Chance(&rng, 0.5);
  const physics::Airframe airframe = sar ? physics::Sar15Airframe() : physics::ThesisAirframe();
  static const char* kStrategies[] = {"distributed", "squadron_centralised",
                                      "squadron_decentralised", "hybrid"};
  const int pick = Int(&rng, 0, 3);
  const std::string strategy = kStrategies[pick];
  const double max_m2 =
      SweepableArea(airframe, searchers, height_m, kBoundRatio[pick], 1e6 * g.max_area_km2);
  const double min_m2 = std::min(1e6 * g.min_area_km2, max_m2);
  const double area_m2 = std::exp(Uniform(&rng, std::log(min_m2), std::log(max_m2)));
  Polygon area = Area(&rng, n, n == 3 || Chance(&rng, 0.5), area_m2);
  // Four seeds in five have a crew at the base swapping spent packs (below); the fifth
  // searches on the packs it took off with, so its area is sized again to one pack against
  // the farthest the base can be from a corner (FitOnePack).
  const bool swaps = seed % 5 != 0;
  if (!swaps) FitOnePack(airframe, searchers, height_m, kBoundRatio[pick], &area);
  std::vector<Eigen::Vector2d> peaks;
  const std::string peak_yaml =
      g.max_peak_m > 0.0 ? PeaksYaml(&rng, area, g.max_peak_m, &peaks) : "";
  const Eigen::Vector2d base = BaseFor(&rng, area);
  std::ostringstream y;
  y << "# generated by swarm::mission::RandomScenarioYaml, seed " << seed << "\n";
  y << "name: random_" << seed << "\nseed: " << seed << "\ntime_scale: 50\nstrategy: " << strategy
    << "\n";
  y << "area: {polygon_enu_m: [";
  for (size_t k = 0; k < area.size(); ++k) y << (k ? ", " : "") << Point(area[k]);
  y << "]}\nbase_enu_m: " << Point(base) << "\nsearch_height_m: " << Num(height_m)
    << "\ncoverage_cell_m: 10\nmax_duration_s: 3600\n";
  if (Chance(&rng, 0.5)) y << "rescue_dispatch: as_found\n";
  // One seed in four flies the thesis' fixed rescue level; drawn from the seed, not the stream,
  // so the rest of a seed's scenario is what it was before the key existed.
  if (seed % 4 == 3) y << "rescue_level: fixed\n";
  // Four seeds in five have a crew at the base swapping spent packs, in 90-180 s (likewise
  // from the seed); the fifth searches on the packs it took off with, in a wind of up to
  // kOnePackWindMS: the area is sized to one pack in still air.
  if (swaps) y << "battery_swap_s: " << 60 + 30 * (seed % 5) << "\n";
  // A wind the airframe is flown in at the top layer (the loader refuses stronger ones), and in
  // which a sortie reaches the area's farthest vertex and comes back at that level: the rescue
  // level, or the search level, with every agent's layer above it.
  const double top_m = rescuers > 0 ? std::max(height_m, Scenario{}.rescue_height_m) : height_m;
  const double top_layer_m = top_m + kLayerSpacingM * agents;
  const double far_m = FarthestVertexM(area, base);
  const double max_wind = swaps ? g.max_wind_m_s : std::min(g.max_wind_m_s, kOnePackWindMS);
  y << WindYaml(
      &rng, max_wind,
      std::min(FlyableW20(airframe, top_layer_m), ReachableW20(airframe, top_layer_m, far_m)));
  if (!peaks.empty()) y << "terrain:\n  peaks:\n" << peak_yaml;
  if (strategy == "hybrid") {
    y << "meeting_points_enu_m: [";
    for (int k = 0; k < searchers; ++k) y << (k ? ", " : "") << Point(InsidePoint(&rng, area));
    y << "]\n";
  }
  // As many survivors as the rescuers can serve: the collections a battery flies each.
  const int trips = TripsPerBattery(airframe, far_m, top_layer_m);
  const int nsurv =
      Int(&rng, 0, rescuers > 0 ? std::min(g.max_survivors, trips * rescuers) : g.max_survivors);
  y << SurvivorsYaml(&rng, area, peaks, nsurv) << AgentsYaml(base, agents, searchers, sar);
  return y.str();
}

}  // namespace swarm::mission
