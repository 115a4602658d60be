// Scenario loading and validation: every problem is collected and reported with its line.
#include "swarm/mission/scenario.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "swarm/mission/yaml_checker.hpp"
#include "swarm/physics/airframe.hpp"
#include "swarm/planning/geometry.hpp"

namespace swarm::mission {
namespace {

using Checker = YamlChecker;

constexpr double kBig = 1e6;  // metres: nothing in a scenario is farther than 1000 km
// Documented limits (docs/scenario-format.md): an area is one region on the wire (at most 256
// vertices); agent ids are DDS participant ids (at most 100); a survivor list beyond a thousand
// is a generator's mistake, and made start-up take seconds.
constexpr std::size_t kMaxAreaVertices = 256;
constexpr std::size_t kMaxAgents = 100;
constexpr std::size_t kMaxSurvivors = 1000;

const std::map<std::string, Strategy> kStrategies = {
    {"squadron_centralised", Strategy::kSquadronCentralised},
    {"squadron_decentralised", Strategy::kSquadronDecentralised},
    {"distributed", Strategy::kDistributed},
    {"hybrid", Strategy::kHybrid},
};
const std::map<std::string, types::Role> kRoles = {
    {"search", types::Role::kSearch},
    {"rescue", types::Role::kRescue},
};

// Whether segments ab and cd share a point (touching counts).
bool SegmentsMeet(const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b,
                  const Eigen::Vector2d& c,
                  const Eigen::Vector2d& d) {
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return (p.x() - o.x()) * (q.y() - o.y()) - (p.y() - o.y()) * (q.x() - o.x());
  };
  auto within = [](const Eigen::Vector2d& o, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return q.x() >= std::min(o.x(), p.x()) && q.x() <= std::max(o.x(), p.x()) &&
           q.y() >= std::min(o.y(), p.y()) && q.y() <= std::max(o.y(), p.y());
  };
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return (d1 == 0 && within(c, d, a)) || (d2 == 0 && within(c, d, b)) ||
         (d3 == 0 && within(a, b, c)) || (d4 == 0 && within(a, b, d));
}

// The first pair of edges (i, j) of a closed polygon that meet other than at their shared
// vertex, if any. Edge i runs from vertex i to vertex i + 1.
std::optional<std::pair<std::size_t, std::size_t>> FirstCrossing(
    const std::vector<Eigen::Vector2d>& v) {
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (SegmentsMeet(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])) return std::pair{i, j};
    }
  }
  return std::nullopt;
}

void ReadArea(Checker& c, const YAML::Node& root, Scenario* s) {
  const YAML::Node area = root["area"];
  if (!area.IsDefined()) {
    c.Problem(root, "area", "is required");
    return;
  }
  if (!c.Keys(area, "area", {"x_min_m", "y_min_m", "x_max_m", "y_max_m", "polygon_enu_m"})) return;
  if (area["polygon_enu_m"].IsDefined()) {
    const YAML::Node poly = area["polygon_enu_m"];
    if (area["x_min_m"].IsDefined() || area["x_max_m"].IsDefined()) {
      c.Problem(area, "area", "give either polygon_enu_m or the x/y bounds, not both");
    }
    if (!poly.IsSequence() || poly.size() < 3) {
      c.Problem(poly, "area.polygon_enu_m", "must list at least 3 [x, y] vertices",
                Checker::Shown(poly));
      return;
    }
    if (poly.size() > kMaxAreaVertices) {
      c.Problem(poly, "area.polygon_enu_m",
                "has more than " + std::to_string(kMaxAreaVertices) +
                    " vertices (an area travels as one region of at most that many)",
                std::to_string(poly.size()));
      return;
    }
    for (size_t i = 0; i < poly.size(); ++i) {
      Eigen::Vector2d p;
      if (c.Point2(poly[i], "area.polygon_enu_m[" + std::to_string(i) + "]", &p)) {
        s->area_W.push_back(p);
      }
    }
    // Orient counter-clockwise so downstream geometry can rely on it.
    double twice_area = 0.0;
    for (size_t i = 0; i < s->area_W.size(); ++i) {
      const auto& a = s->area_W[i];
      const auto& b = s->area_W[(i + 1) % s->area_W.size()];
      twice_area += a.x() * b.y() - b.x() * a.y();
    }
    if (const auto crossing = FirstCrossing(s->area_W)) {
      c.Problem(poly, "area.polygon_enu_m",
                "edges " + std::to_string(crossing->first) + " and " +
                    std::to_string(crossing->second) +
                    " cross: the area must be a simple polygon (list its vertices in order "
                    "around it)");
    } else if (std::abs(twice_area) < 1e-9) {
      c.Problem(poly, "area.polygon_enu_m", "encloses no area");
    } else if (twice_area < 0) {
      std::reverse(s->area_W.begin(), s->area_W.end());
    }
    return;
  }
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  c.Number(area, "x_min_m", "area", -kBig, kBig, &x0, true);
  c.Number(area, "y_min_m", "area", -kBig, kBig, &y0, true);
  c.Number(area, "x_max_m", "area", -kBig, kBig, &x1, true);
  c.Number(area, "y_max_m", "area", -kBig, kBig, &y1, true);
  if (area["x_max_m"].IsDefined() && x1 <= x0) {
    c.Problem(area["x_max_m"], "area.x_max_m", "must be greater than x_min_m",
              area["x_max_m"].Scalar());
  }
  if (area["y_max_m"].IsDefined() && y1 <= y0) {
    c.Problem(area["y_max_m"], "area.y_max_m", "must be greater than y_min_m",
              area["y_max_m"].Scalar());
  }
  s->area_W = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

void ReadWind(Checker& c, const YAML::Node& root, WindSpec* w) {
  const YAML::Node n = root["wind"];
  if (!n.IsDefined()) return;
  if (!c.Keys(n, "wind", {"speed_20ft_m_s", "from_direction_deg", "turbulence", "gusts"})) return;
  c.Number(n, "speed_20ft_m_s", "wind", 0.0, 30.0, &w->speed_20ft_m_s);
  c.Number(n, "from_direction_deg", "wind", 0.0, 360.0, &w->from_direction_deg);
  c.Bool(n, "turbulence", "wind", &w->turbulence);
  const YAML::Node gusts = n["gusts"];
  if (!gusts.IsDefined()) return;
  if (!gusts.IsSequence()) {
    c.Problem(gusts, "wind.gusts", "must be a list", Checker::Shown(gusts));
    return;
  }
  for (size_t i = 0; i < gusts.size(); ++i) {
    const std::string path = "wind.gusts[" + std::to_string(i) + "]";
    if (!c.Keys(gusts[i], path, {"start_s", "duration_s", "amplitude_m_s"})) continue;
    Gust g;
    c.Number(gusts[i], "start_s", path, 0.0, 1e6, &g.start_s, true);
    c.Number(gusts[i], "duration_s", path, 1e-3, 1e6, &g.duration_s, true);
    c.Number(gusts[i], "amplitude_m_s", path, -30.0, 30.0, &g.amplitude_m_s, true);
    w->gusts.push_back(g);
  }
}

void ReadTerrain(Checker& c, const YAML::Node& root, Scenario* s) {
  const YAML::Node n = root["terrain"];
  if (!n.IsDefined()) return;
  if (!c.Keys(n, "terrain", {"peaks"})) return;
  const YAML::Node peaks = n["peaks"];
  if (!peaks.IsDefined()) return;
  if (!peaks.IsSequence()) {
    c.Problem(peaks, "terrain.peaks", "must be a list", Checker::Shown(peaks));
    return;
  }
  for (size_t i = 0; i < peaks.size(); ++i) {
    const std::string path = "terrain.peaks[" + std::to_string(i) + "]";
    if (!c.Keys(peaks[i], path, {"center_enu_m", "height_m", "width_x_m", "width_y_m"})) continue;
    TerrainPeak p;
    if (peaks[i]["center_enu_m"].IsDefined()) {
      c.Point2(peaks[i]["center_enu_m"], path + ".center_enu_m", &p.center_W);
    } else {
      c.Problem(peaks[i], path + ".center_enu_m", "is required");
    }
    c.Number(peaks[i], "height_m", path, 0.0, 9000.0, &p.height_m, true);
    c.Number(peaks[i], "width_x_m", path, 1.0, kBig, &p.width_x_m, true);
    c.Number(peaks[i], "width_y_m", path, 1.0, kBig, &p.width_y_m, true);
    s->terrain.push_back(p);
  }
}

void ReadObstacles(Checker& c, const YAML::Node& root, Scenario* s) {
  const YAML::Node n = root["obstacles"];
  if (!n.IsDefined()) return;
  if (!n.IsSequence()) {
    c.Problem(n, "obstacles", "must be a list", Checker::Shown(n));
    return;
  }
  const std::map<std::string, ObstacleKind> kinds = {{"cylinder", ObstacleKind::kCylinder},
                                                     {"wall", ObstacleKind::kWall}};
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string path = "obstacles[" + std::to_string(i) + "]";
    const YAML::Node o = n[i];
    if (!c.Keys(o, path,
                {"kind", "center_enu_m", "radius_m", "from_enu_m", "to_enu_m", "thickness_m",
                 "height_m"})) {
      continue;
    }
    Obstacle ob;
    c.Choice(o, "kind", path, kinds, &ob.kind, true);
    c.Number(o, "height_m", path, 0.1, 9000.0, &ob.height_m, true);
    if (ob.kind == ObstacleKind::kCylinder) {
      if (o["center_enu_m"].IsDefined()) {
        c.Point2(o["center_enu_m"], path + ".center_enu_m", &ob.center_W);
      } else {
        c.Problem(o, path + ".center_enu_m", "is required for a cylinder");
      }
      c.Number(o, "radius_m", path, 0.01, kBig, &ob.radius_m, true);
    } else {
      for (const char* key : {"from_enu_m", "to_enu_m"}) {
        if (!o[key].IsDefined()) c.Problem(o, path + "." + key, "is required for a wall");
      }
      if (o["from_enu_m"].IsDefined()) c.Point2(o["from_enu_m"], path + ".from_enu_m", &ob.from_W);
      if (o["to_enu_m"].IsDefined()) c.Point2(o["to_enu_m"], path + ".to_enu_m", &ob.to_W);
      ob.thickness_m = 0.5;
      c.Number(o, "thickness_m", path, 0.01, 1000.0, &ob.thickness_m);
    }
    s->obstacles.push_back(ob);
  }
}

void ReadSurvivors(Checker& c, const YAML::Node& root, Scenario* s) {
  const YAML::Node n = root["survivors"];
  if (!n.IsDefined()) return;
  if (!n.IsSequence()) {
    c.Problem(n, "survivors", "must be a list", Checker::Shown(n));
    return;
  }
  if (n.size() > kMaxSurvivors) {
    c.Problem(n, "survivors", "lists more than " + std::to_string(kMaxSurvivors) + " survivors",
              std::to_string(n.size()));
    return;
  }
  std::set<int> ids;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string path = "survivors[" + std::to_string(i) + "]";
    if (!c.Keys(n[i], path, {"id", "position_enu_m"})) continue;
    Survivor sv;
    long long id = 0;
    c.Integer(n[i], "id", path, 1, 1000000, &id, true);
    sv.id = static_cast<int>(id);
    if (id != 0 && !ids.insert(sv.id).second) {
      c.Problem(n[i]["id"], path + ".id", "duplicate survivor id", n[i]["id"].Scalar());
    }
    if (n[i]["position_enu_m"].IsDefined()) {
      if (c.Point2(n[i]["position_enu_m"], path + ".position_enu_m", &sv.p_W) &&
          !s->area_W.empty() && !PolygonContains(s->area_W, sv.p_W)) {
        c.Problem(n[i]["position_enu_m"], path + ".position_enu_m", "is outside the area",
                  "[" + std::to_string(sv.p_W.x()) + ", " + std::to_string(sv.p_W.y()) + "]");
      }
    } else {
      c.Problem(n[i], path + ".position_enu_m", "is required");
    }
    s->survivors.push_back(sv);
  }
}

void ReadAgents(Checker& c, const YAML::Node& root, Scenario* s) {
  const YAML::Node n = root["agents"];
  if (!n.IsDefined()) {
    c.Problem(root, "agents", "is required");
    return;
  }
  if (!n.IsSequence() || n.size() == 0) {
    c.Problem(n, "agents", "must be a non-empty list", Checker::Shown(n));
    return;
  }
  if (n.size() > kMaxAgents) {
    c.Problem(n, "agents", "lists more than " + std::to_string(kMaxAgents) + " agents",
              std::to_string(n.size()));
    return;
  }
  std::map<std::string, std::string> airframes;
  for (const auto& a : KnownAirframes()) airframes[a] = a;
  std::set<int> ids;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string path = "agents[" + std::to_string(i) + "]";
    const YAML::Node a = n[i];
    if (!c.Keys(a, path, {"id", "role", "start_enu_m", "airframe"})) continue;
    AgentSpec spec;
    spec.line = Checker::LineOf(a);
    long long id = 0;
    // Ids map to DDS participant ids (ports 7410 + 2*id), so they stay below 100.
    c.Integer(a, "id", path, 1, 100, &id, true);  // the DDS participant id: comms::kMaxAgentId
    spec.id = static_cast<types::AgentId>(id);
    if (id != 0 && !ids.insert(static_cast<int>(id)).second) {
      c.Problem(a["id"], path + ".id", "duplicate agent id", a["id"].Scalar());
    }
    c.Choice(a, "role", path, kRoles, &spec.role, true);
    c.Choice(a, "airframe", path, airframes, &spec.airframe);
    if (a["start_enu_m"].IsDefined()) {
      Eigen::VectorXd v;
      if (c.Vector(a["start_enu_m"], path + ".start_enu_m", 3, &v)) {
        spec.start_W = v;
        // A base may be outside the area (it usually is), but not in another county.
        const double off_m =
            s->area_W.empty() ? 0.0 : DistanceToPolygon(s->area_W, spec.start_W.head<2>());
        if (off_m > kMaxStartDistanceM) {
          std::ostringstream got, why;
          got << "[" << v(0) << ", " << v(1) << ", " << v(2) << "]";
          why << "is " << std::lround(off_m) << " m from the area (at most "
              << std::lround(kMaxStartDistanceM) << " m)";
          c.Problem(a["start_enu_m"], path + ".start_enu_m", why.str(), got.str());
        }
        if (v(2) < 0.0) {
          c.Problem(a["start_enu_m"][2], path + ".start_enu_m[2]", "must not be below ground",
                    a["start_enu_m"][2].Scalar());
        }
      }
    } else {
      c.Problem(a, path + ".start_enu_m", "is required");
    }
    s->agents.push_back(spec);
  }
}

void ReadMeetingPoints(Checker& c, const YAML::Node& root, Scenario* s) {
  const YAML::Node mp = root["meeting_points_enu_m"];
  if (!mp.IsDefined()) return;
  if (!mp.IsSequence()) {
    c.Problem(mp, "meeting_points_enu_m", "must be a list of [x, y]", Checker::Shown(mp));
    return;
  }
  for (size_t i = 0; i < mp.size(); ++i) {
    Eigen::Vector2d p;
    const std::string field = "meeting_points_enu_m[" + std::to_string(i) + "]";
    if (!c.Point2(mp[i], field, &p)) continue;
    if (!s->area_W.empty() && !PolygonContains(s->area_W, p)) {
      c.Problem(mp[i], field, "is outside the area");
    }
    s->meeting_points_W.push_back(p);
  }
}

// The mean wind where the agents fly must be one their airframes can make headway home in.
void CheckWindEnvelope(Checker& c, const YAML::Node& root, const Scenario& s) {
  if (s.wind.speed_20ft_m_s <= 0.0 || !root["wind"].IsDefined()) return;
  const bool rescuers = std::any_of(s.agents.begin(), s.agents.end(), [](const AgentSpec& a) {
    return a.role == types::Role::kRescue;
  });
  const double height_m =
      rescuers ? std::max(s.search_height_m, s.rescue_height_m) : s.search_height_m;
  const double wind_m_s = physics::WindModel(s.wind, 0).MeanAt(height_m).norm();
  std::set<std::string> said;
  for (const auto& a : s.agents) {
    physics::Airframe airframe;
    if (!said.insert(a.airframe).second || !physics::AirframeByName(a.airframe, &airframe))
      continue;
    const double limit_m_s = physics::FlyableWind(airframe);
    if (wind_m_s <= limit_m_s) continue;
    std::ostringstream why, got;
    why.precision(3);
    why << "is " << wind_m_s << " m/s at " << height_m << " m above ground, where the agents fly: "
        << "more than the " << limit_m_s << " m/s the " << a.airframe << " airframe is flown in ("
        << 100.0 * physics::kFlyableWindFraction << " % of its "
        << physics::MaxLevelAirspeed(airframe)
        << " m/s top airspeed), so it could not make its way home; fly lower or with a faster "
           "airframe";
    got << s.wind.speed_20ft_m_s;
    c.Problem(root["wind"]["speed_20ft_m_s"], "wind.speed_20ft_m_s", why.str(), got.str());
  }
}

Scenario Parse(const YAML::Node& root, Checker& c) {
  Scenario s;
  if (!c.Keys(root, "",
              {"name",
               "description",
               "seed",
               "time_scale",
               "area",
               "base_enu_m",
               "strategy",
               "search_height_m",
               "rescue_height_m",
               "rescue_dispatch",
               "rescue_level",
               "coverage_cell_m",
               "max_duration_s",
               "battery_swap_s",
               "fault_injection",
               "comms",
               "wind",
               "terrain",
               "obstacles",
               "survivors",
               "meeting_points_enu_m",
               "agents"})) {
    return s;
  }
  c.Text(root, "name", "", &s.name, true);
  c.Text(root, "description", "", &s.description);
  long long seed = 1;
  c.Integer(root, "seed", "", 0, std::numeric_limits<long long>::max(), &seed);
  s.seed = static_cast<std::uint64_t>(seed);
  c.Number(root, "time_scale", "", types::kMinTimeScale, types::kMaxTimeScale, &s.time_scale);
  ReadArea(c, root, &s);
  if (root["base_enu_m"].IsDefined()) {
    c.Point2(root["base_enu_m"], "base_enu_m", &s.base_W);
  } else {
    c.Problem(root, "base_enu_m", "is required");
  }
  c.Choice(root, "strategy", "", kStrategies, &s.strategy);
  c.Number(root, "search_height_m", "", 1.0, 1000.0, &s.search_height_m);
  c.Number(root, "rescue_height_m", "", 1.0, 1000.0, &s.rescue_height_m);
  {
    static const std::map<std::string, bool> kDispatch = {{"after_search", false},
                                                          {"as_found", true}};
    c.Choice(root, "rescue_dispatch", "", kDispatch, &s.rescue_as_found);
    static const std::map<std::string, bool> kLevel = {{"terrain", false}, {"fixed", true}};
    c.Choice(root, "rescue_level", "", kLevel, &s.rescue_fixed_level);
  }
  c.Number(root, "coverage_cell_m", "", 0.5, 1000.0, &s.coverage_cell_m);
  c.Number(root, "max_duration_s", "", 1.0, 1e6, &s.max_duration_s);
  c.Number(root, "battery_swap_s", "", 0.0, 3600.0, &s.battery_swap_s);
  c.Bool(root, "fault_injection", "", &s.fault_injection);
  if (root["comms"].IsDefined() &&
      c.Keys(root["comms"], "comms",
             {"state_rate_hz", "leader_relays", "range_m", "security", "full_rate_agents"})) {
    c.Number(root["comms"], "state_rate_hz", "comms", 0.5, 200.0, &s.comms.state_rate_hz);
    long long full_rate = s.comms.full_rate_agents;
    c.Integer(root["comms"], "full_rate_agents", "comms", 1, 1000000, &full_rate);
    s.comms.full_rate_agents = static_cast<int>(full_rate);
    c.Number(root["comms"], "range_m", "comms", 0.0, 1e6, &s.comms.range_m);
    c.Bool(root["comms"], "leader_relays", "comms", &s.comms.leader_relays);
    if (const YAML::Node sec = root["comms"]["security"]; sec.IsDefined()) {
      if (!sec.IsScalar() || sec.Scalar().empty()) {
        c.Problem(sec, "comms.security", "must be the directory swarm_pki made",
                  Checker::Shown(sec));
      } else {
        s.comms.security_dir = sec.Scalar();  // relative to the file: resolved on loading
      }
    }
  }
  ReadWind(c, root, &s.wind);
  ReadTerrain(c, root, &s);
  ReadObstacles(c, root, &s);
  ReadSurvivors(c, root, &s);
  ReadMeetingPoints(c, root, &s);
  ReadAgents(c, root, &s);
  CheckWindEnvelope(c, root, s);
  return s;
}

}  // namespace

const char* ToString(Strategy strategy) {
  for (const auto& kv : kStrategies) {
    if (kv.second == strategy) return kv.first.c_str();
  }
  return "?";
}

const std::vector<std::string>& KnownAirframes() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const auto& a : physics::AllAirframes()) names.push_back(a.name);
    return names;
  }();
  return kNames;
}

physics::Airframe AirframeOf(const AgentSpec& agent) {
  physics::Airframe a;
  std::string error;
  if (!physics::AirframeByName(agent.airframe, &a)) {
    throw std::invalid_argument("unknown airframe '" + agent.airframe + "'");
  }
  if (!a.IsValid(&error)) throw std::invalid_argument(error);
  return a;
}

bool PolygonContains(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  return planning::Contains(poly, p);
}

double DistanceToPolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  if (poly.size() < 3 || planning::Contains(poly, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d ab = poly[i] - poly[j];
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - poly[j]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (poly[j] + u * ab - p).norm());
  }
  return best;
}

double Scenario::TrafficScale() const {
  if (comms.full_rate_agents < 1) return 1.0;
  return std::max(1.0,
                  static_cast<double>(agents.size()) / static_cast<double>(comms.full_rate_agents));
}

const AgentSpec* Scenario::FindAgent(types::AgentId id) const {
  for (const auto& a : agents) {
    if (a.id == id) return &a;
  }
  return nullptr;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> Scenario::AreaBounds() const {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const auto& v : area_W) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

double Scenario::AreaSize() const { return planning::Area(area_W); }

ScenarioError::ScenarioError(std::vector<std::string> problems)
    : std::runtime_error([&] {
        std::string all;
        for (const auto& p : problems) all += (all.empty() ? "" : "\n") + p;
        return all;
      }()),
      problems_(std::move(problems)) {}

std::uint64_t TextDigest(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a, 64 bits
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

Scenario ParseScenario(const std::string& yaml_text, const std::string& source) {
  Checker c(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    c.Problem(e.mark.line + 1, "(syntax)", e.msg);
    throw ScenarioError(c.problems());
  }
  if (!root.IsDefined() || root.IsNull()) {
    c.Problem(1, "(document)", "is empty");
    throw ScenarioError(c.problems());
  }
  Scenario s = Parse(root, c);
  if (!c.clean()) throw ScenarioError(c.problems());
  s.source = source;
  s.digest = TextDigest(yaml_text);
  return s;
}

Scenario LoadScenarioFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError({path + ":0: (file): is a directory, not a scenario file"});
  }
  std::ifstream in(path);
  if (!in) throw ScenarioError({path + ":0: (file): cannot be read"});
  std::ostringstream text;
  text << in.rdbuf();
  Scenario s = ParseScenario(text.str(), path);
  if (!s.comms.security_dir.empty() && s.comms.security_dir.front() != '/') {
    const auto slash = path.find_last_of('/');
    if (slash != std::string::npos)
      s.comms.security_dir = path.substr(0, slash + 1) + s.comms.security_dir;
  }
  return s;
}

}  // namespace swarm::mission
