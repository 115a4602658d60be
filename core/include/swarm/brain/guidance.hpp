// Guidance: the flight plan as a 3-D polyline with a speed per leg, and a follower that moves a
// reference point ("carrot") along it with bounded acceleration, slowing for corners, flying
// the curves its gentle vertices sample at the speed their radius allows, and waiting for a
// vehicle that lags. Its output is the flight controller's flat setpoint.
// Pure and deterministic.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "swarm/control/flatness.hpp"
#include "swarm/physics/terrain.hpp"
#include "swarm/planning/geometry.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::brain {

/// One straight leg to `to_W` at up to `speed_m_s`; `mode` is what the agent reports while on it.
struct Leg {
  Eigen::Vector3d to_W = Eigen::Vector3d::Zero();
  double speed_m_s = 1.0;
  types::Mode mode = types::Mode::kTransit;
};

struct GuidanceParams {
  double accel_m_s2 = 3.0;        ///< along-path acceleration and braking of the reference
  double corner_speed_m_s = 0.5;  ///< through a turn sharper than 30 degrees
  double max_lead_m = 6.0;        ///< the reference waits this far ahead along the way (3x in all)
  /// Across the path on a curve (a turn sampled by gentle vertices): the speed there is at most
  /// sqrt(turn_accel_m_s2 * radius). A turn of radius v^2 / turn_accel_m_s2 is flown at v.
  double turn_accel_m_s2 = 5.0;
  bool IsValid(std::string* error) const;
};

class PathFollower {
 public:
  /// @throws std::invalid_argument if `params` is not valid.
  explicit PathFollower(const GuidanceParams& params = {});

  /// Starts a new plan from `from_W` (normally where the vehicle is) at rest.
  void Set(const Eigen::Vector3d& from_W, std::vector<Leg> legs);
  /// Appends legs to the plan being flown.
  void Append(const std::vector<Leg>& legs);
  /// Advances the reference by dt and returns the setpoint, yaw held at `yaw_rad`.
  control::FlatOutput Step(const Eigen::Vector3d& vehicle_p_W, double dt, double yaw_rad);
  /// Stops the reference where it is: a later Step accelerates again from rest.
  void Stop() { speed_ = 0.0; }
  /// A setpoint that holds the reference where it is.
  control::FlatOutput Hold(double yaw_rad) const;

  bool Done() const { return leg_ >= legs_.size(); }
  /// The mode of the leg being flown (of the last leg once done).
  types::Mode mode() const;
  const Eigen::Vector3d& reference() const { return p_; }
  /// Where the plan ends.
  Eigen::Vector3d End() const { return legs_.empty() ? p_ : legs_.back().to_W; }
  /// Length still to fly, m.
  double Remaining() const;
  /// The velocity the reference flies on at along its leg at the leg's speed (zero once done),
  /// whether it is moving now or held.
  Eigen::Vector3d Onward() const;

 private:
  struct Turn {
    double angle_rad = 0.0;
    Eigen::Vector3d curvature_W = Eigen::Vector3d::Zero();  ///< 1/m, towards the turn
  };
  Eigen::Vector3d LegStart(size_t leg) const;
  Turn TurnAt(size_t leg) const;
  double ExitSpeed(size_t leg) const;

  GuidanceParams params_;
  std::vector<Leg> legs_;
  size_t leg_ = 0;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();        // the reference
  Eigen::Vector3d start_W_ = Eigen::Vector3d::Zero();  // where the plan started
  double speed_ = 0.0;
  Eigen::Vector3d dir_ = Eigen::Vector3d::UnitX();
};

/// Below this height above its ground a transit is a departure: climbed straight up.
constexpr double kDepartureHeightM = 15.0;

/// Levels a departure may cross at: offset_m + k period_m, the lowest that is high enough.
/// With offset the agent's layer above a common level and period the whole stack of layers,
/// two agents' levels always differ by a layer at least, whatever the terrain asks of each.
struct LevelLattice {
  double offset_m = 0.0;
  double period_m = 0.0;  ///< 0: any level
};

/// The lowest level on the lattice at or above `level_m` (and not under its offset).
double OnLattice(const LevelLattice& lattice, double level_m);
/// The lowest level offset_m + k period_m, k any integer, at or above `level_m`: the lattice
/// extended below its offset.
double AtOrAbove(const LevelLattice& lattice, double level_m);

/// Legs from `from_W` to `to_W` avoiding the terrain: straight up (or down) to a level that
/// clears the terrain under the straight line by `clearance_m`, across, then to `to_W`. In the
/// air over open ground the climb is a diagonal on the way; a departure (from under
/// kDepartureHeightM) climbs to the level before it moves across, a level on `lattice`.
std::vector<Leg> TransitLegs(const physics::Terrain& terrain,
                             const Eigen::Vector3d& from_W,
                             const Eigen::Vector3d& to_W,
                             double clearance_m,
                             double speed_m_s,
                             double vertical_speed_m_s,
                             types::Mode mode,
                             const LevelLattice& lattice = {});

/// How a setpoint is brought to a moving target (a squadron member to its slot).
struct JoinLimits {
  double speed_m_s = 15.0;     ///< horizontal closing speed of the setpoint, at most
  double descent_m_s = 3.0;    ///< the setpoint comes down no faster
  double max_lead_m = 6.0;     ///< horizontally it leads the vehicle by no more
  double climb_lead_m = 10.0;  ///< vertically it leads the vehicle upwards by no more
  double climb_first_m = 5.0;  ///< a vehicle this far below the level climbs before it moves on
};

/// One step of a setpoint `ref_W` towards `target_W` at `level_m` (the level that clears the
/// way there): up at the pace of the vehicle, down at the descent rate, across at the closing
/// speed while the vehicle is not far below the level, never far ahead of `vehicle_W`. On a
/// target that moves slower than the closing speed, with the vehicle close, it is the target.
Eigen::Vector3d StepTowards(const Eigen::Vector3d& ref_W,
                            const Eigen::Vector2d& target_W,
                            double level_m,
                            const Eigen::Vector3d& vehicle_W,
                            double dt_s,
                            const JoinLimits& limits = {});

/// Highest terrain over a polygon (sampled on a grid of `step_m`, corners included).
double MaxTerrain(const physics::Terrain& terrain, const planning::Polygon& area, double step_m);

/// Highest terrain under the segment a-b (sampled every `step_m`).
double MaxTerrainAlong(const physics::Terrain& terrain,
                       const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b,
                       double step_m);

}  // namespace swarm::brain
