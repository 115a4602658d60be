// The scenario model: the area, base, agents, survivors, terrain, obstacles and wind of one
// mission, and its loader with validation that names file, line, field and value.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/physics/airframe.hpp"
#include "swarm/physics/terrain.hpp"
#include "swarm/physics/wind.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::mission {

/// Search strategies of thesis chapter 6.
enum class Strategy : std::uint8_t {
  kSquadronCentralised,    ///< formation sweep, the leader plans (6.3.1)
  kSquadronDecentralised,  ///< formation sweep, every agent plans its own slot (6.3.1)
  kDistributed,            ///< one sub-area per agent (6.3.2)
  kHybrid,                 ///< expanding/contour plan with meeting points (6.5.2)
};
const char* ToString(Strategy strategy);

/// One Gaussian terrain peak (thesis eq. 5.2).
using TerrainPeak = physics::TerrainPeak;

enum class ObstacleKind : std::uint8_t { kCylinder, kWall };

/// A vertical cylinder (centre, radius) or a wall (segment from..to with a thickness).
struct Obstacle {
  ObstacleKind kind = ObstacleKind::kCylinder;
  Eigen::Vector2d center_W = Eigen::Vector2d::Zero();  ///< cylinder
  double radius_m = 0.0;                               ///< cylinder
  Eigen::Vector2d from_W = Eigen::Vector2d::Zero();    ///< wall
  Eigen::Vector2d to_W = Eigen::Vector2d::Zero();      ///< wall
  double thickness_m = 0.0;                            ///< wall
  double height_m = 0.0;                               ///< above terrain
};

/// Wind of the scenario: mean wind at 20 ft, its direction, turbulence and gust windows.
using Gust = physics::GustWindow;
using WindSpec = physics::WindParams;

struct Survivor {
  int id = 0;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< on the terrain surface
};

struct AgentSpec {
  types::AgentId id = types::kNoAgent;
  types::Role role = types::Role::kSearch;
  Eigen::Vector3d start_W = Eigen::Vector3d::Zero();
  std::string airframe = "thesis";
  int line = 0;  ///< where it was declared, for later messages
};

/// Rates are wall-clock: they set real network traffic, whatever the time scale.
struct CommsSpec {
  double state_rate_hz = 10.0;
  bool leader_relays = false;  ///< only the leader talks to the ground station (thesis 6.5.2)
  /// Radio range, for "in range" in re-allocation (thesis alg. 6.1); 0: unlimited.
  double range_m = 0.0;
  /// DDS-Security on, with the PKI directory swarm_pki made (relative to the scenario file
  /// when loaded from one); empty: off.
  std::string security_dir;
  /// Up to this many agents every periodic message runs at its configured rate. Above, each
  /// period (states, coverage, snapshots, participant announcements) and each timeout built on
  /// one grows as agents / full_rate_agents, so that what one agent hears per second stays
  /// what it hears in a swarm of full_rate_agents (it hears every other agent): failures are
  /// then detected that much later. 25 suits processes sharing one 2-core machine; agents on
  /// their own computers may raise it as far as their radio allows.
  int full_rate_agents = 25;
};

struct Scenario {
  std::string source;  ///< file it came from
  /// FNV-1a 64 of the file's text: every agent of one mission states it, so an agent started
  /// with another file (or another version of it) is told apart. Byte for byte: a copy whose
  /// line endings changed is another scenario.
  std::uint64_t digest = 0;
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  double time_scale = 1.0;              ///< mission seconds per wall second
  std::vector<Eigen::Vector2d> area_W;  ///< polygon, counter-clockwise
  Eigen::Vector2d base_W = Eigen::Vector2d::Zero();
  Strategy strategy = Strategy::kDistributed;
  double search_height_m = 100.0;
  /// The fixed level rescuers transit at (with `rescue_fixed_level`; raised where the terrain on
  /// the way asks for more). Also which role holds the lower altitude layers (LayerRank).
  double rescue_height_m = 120.0;
  /// Rescuers transit at rescue_height_m (the thesis' 120 m), not at the lowest level that
  /// clears the terrain on their way (the default, `rescue_level: terrain`).
  bool rescue_fixed_level = false;
  /// Rescuers go once the search is complete (thesis 6.5.2), or as survivors are reported.
  bool rescue_as_found = false;
  /// The mission allows fault injection: agents honour swarm/fault (as with --accept-faults)
  /// and the console offers it. Off by default: a real mission takes no faults.
  bool fault_injection = false;
  double coverage_cell_m = 10.0;
  double max_duration_s = 3600.0;
  /// A ground crew at the base swaps the pack of an agent that landed there with less than
  /// kSwapBelowSoc (vehicle.hpp) left, this many seconds after the touchdown; the agent flies again
  /// where work is left. 0: no swap, the pack it took off with is all it has.
  double battery_swap_s = 0.0;
  CommsSpec comms;
  WindSpec wind;
  std::vector<TerrainPeak> terrain;
  std::vector<Obstacle> obstacles;
  std::vector<Survivor> survivors;
  std::vector<Eigen::Vector2d> meeting_points_W;
  std::vector<AgentSpec> agents;

  /// The agent with this id, or nullptr.
  const AgentSpec* FindAgent(types::AgentId id) const;
  /// Axis-aligned bounds of the area: (min, max).
  std::pair<Eigen::Vector2d, Eigen::Vector2d> AreaBounds() const;
  /// Area of the search polygon, m^2.
  double AreaSize() const;
  /// The factor on every periodic message's period: max(1, agents / comms.full_rate_agents).
  double TrafficScale() const;
};

/// Airframe names a scenario may use.
const std::vector<std::string>& KnownAirframes();
/// The airframe an agent flies.
/// @throws std::invalid_argument if its name is unknown or the airframe not valid (the loader
///         refuses both, so never for a loaded scenario).
physics::Airframe AirframeOf(const AgentSpec& agent);

/// True if p lies inside or on the boundary of the polygon.
bool PolygonContains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);
/// Distance from p to the polygon (0 inside or on its edge), m.
double DistanceToPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);
/// Agents may start (their bases may be) outside the area, up to this far from it.
constexpr double kMaxStartDistanceM = 5000.0;
/// Between the agents' altitude layers, one per agent above the search (rescue) height: the
/// default of brain::RouteParams::layer_spacing_m (and what the scenario generator counts the
/// top layer's height by).
constexpr double kLayerSpacingM = 6.0;

/// Thrown by the loader; what() holds every problem, one per line, as
/// `FILE:LINE: FIELD: reason (got VALUE)`.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// FNV-1a 64 of a text (the scenario digest).
std::uint64_t TextDigest(const std::string& text);

/// Parses and validates scenario YAML. `source` names it in messages.
/// @throws ScenarioError listing every problem found.
Scenario ParseScenario(const std::string& yaml_text, const std::string& source);

/// Reads and validates a scenario file.
/// @throws ScenarioError (an unreadable file is one problem).
Scenario LoadScenarioFile(const std::string& path);

}  // namespace swarm::mission
