// What the swarm could have swept: the bound on every coverage claim an agent or the ground
// station merges.
//
// Coverage merges by OR, so one sample claiming every cell would end the search for everyone.
// A cell can only have been swept by a camera that was above it: every state an agent
// publishes says where it was, and from there its camera reaches at most
//   reach = (altitude - lowest ground) * tan(fov / 2) * sqrt(2) + one cell's diagonal
// (the half-diagonal of a level footprint over the lowest ground in the area: a steeper look
// or a slope never reaches further). Each state witnesses the cells within reach of the segment
// from the agent's previous state (states come a few mission seconds apart, and it swept all the
// way). A claim is ANDed with the union of what every agent witnessed: cells outside were not
// swept by anyone who said where they were (yet), and are dropped, counted and held. A sweeper's
// claim often comes before the state that witnesses it: a held cell is taken as soon as a state
// puts a camera within reach of it (Witness returns it). Nothing is taken ahead of a camera, so
// a forged claim of every cell adds only cells some camera was within reach of. A window or a
// snapshot carries other agents' sweeps too (bytes of the sender's merged grid), so the bound is
// the swarm's, not the sender's. A jump faster than `max_speed_m_s` between two states witnesses
// no corridor, only the two ends.
//
// A process that started late (a restart, a ground station resumed) never heard the states of
// agents that swept before it, and their cells come to it in others' snapshots. So a held cell
// is also taken once a second agent claims it too, or at once from a claimer the caller vouches
// for: the leader (which under DDS-Security only the leader's own identity can speak for), or the
// only searcher still alive (no one else is left to confirm anything). One insider among honest
// searchers cannot add a cell no camera reached.
// Pure: no clock, no I/O.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/physics/terrain.hpp"
#include "swarm/planning/coverage.hpp"
#include "swarm/planning/sensor.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::brain {

struct SweepBoundParams {
  planning::CameraParams camera;
  double max_speed_m_s = 40.0;  ///< faster between two states is a jump, not a flight
  bool IsValid(std::string* error) const;
};

class SweepBound {
 public:
  /// @param grid the mission's coverage grid (its shape only).
  /// @throws std::invalid_argument if params are invalid.
  SweepBound(const planning::CoverageGrid& grid,
             const physics::Terrain& terrain,
             SweepBoundParams params = {});

  /// An agent said it was at p_W at mission time t_s. Returns the held cells this puts within a
  /// camera's reach, taken now, as a bitset of the grid's shape (empty when none): the caller
  /// merges them.
  std::vector<std::uint8_t> Witness(types::AgentId agent, const Eigen::Vector3d& p_W, double t_s);
  struct Verdict {
    std::size_t dropped = 0;    ///< claimed cells no witnessed camera reached, held back
    std::size_t confirmed = 0;  ///< such cells taken: a second agent's or a vouched claim
  };
  /// Drops from the claim every cell no witnessed camera reached and no second agent confirmed,
  /// unless the claimer is `vouched` for (the leader, or the only searcher alive). Cells set in
  /// `known` (the caller's grid: its own sweeps and what it took already) are not judged again. A
  /// claim of another grid's shape is left to the caller's shape check.
  Verdict Bound(types::CoverageState* claim, const std::vector<std::uint8_t>& known, bool vouched);
  /// Cells claimed outside the bound and not confirmed yet.
  std::size_t held() const { return held_.size(); }
  /// Whether a cell is within what some agent's camera could have seen.
  bool Reachable(int cell) const { return (mask_[cell / 8] >> (cell % 8)) & 1u; }

 private:
  struct Last {
    Eigen::Vector3d p_W;
    double t_s = 0.0;
  };
  /// Masks the cells within radius_m of segment a-b; held cells among them go to `taken`.
  void MarkCapsule(const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b,
                   double radius_m,
                   std::vector<std::uint8_t>* taken);
  double Reach(double altitude_m) const;

  SweepBoundParams params_;
  Eigen::Vector2d origin_W_;
  double cell_m_;
  int cols_, rows_;
  double floor_m_;  ///< the lowest ground under the grid
  std::vector<std::uint8_t> mask_;
  std::map<types::AgentId, Last> last_;
  std::map<int, types::AgentId> held_;  ///< cells outside the bound: the first agent claiming it
};

}  // namespace swarm::brain
