// Formation control (thesis chapter 4): the communication graph and its matrices (appendix B,
// eq. 4.9), leader-follower consensus references (eq. 4.7), formation shapes by agent count,
// and the first-order sliding-mode formation law (eq. 4.10-4.14).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace swarm::control {

/// Undirected communication graph of n agents; `leaders` marks agents that also see the
/// reference trajectory r(t).
struct FormationGraph {
  Eigen::MatrixXd adjacency;  ///< G^A, symmetric, zero diagonal
  Eigen::VectorXd leaders;    ///< diagonal of G^L, 0 or 1

  Eigen::MatrixXd Degree() const;       ///< G^D
  Eigen::MatrixXd Laplacian() const;    ///< L = G^D - G^A
  Eigen::MatrixXd Interaction() const;  ///< G = L + G^L
  /// G~ = (G^D + G^L)^-1 G (eq. 4.9).
  Eigen::MatrixXd NormalisedInteraction() const;
  /// G is invertible iff the graph is connected and has at least one leader; checked
  /// numerically (smallest singular value).
  bool Invertible() const;
  bool Connected() const;

  /// Every agent linked to every other, agent 0 the leader.
  static FormationGraph Complete(int n);
  /// Agent 0 the leader, every follower linked to the leader and to its neighbours in the list.
  static FormationGraph Chain(int n);
};

/// Eq. 4.7: follower i's reference is the mean over its neighbours of x_j + d_ij (d_ij =
/// d_i - d_j); a leader also averages in r + d_i. `offsets` are d_i0 in the world frame.
Eigen::Vector2d ConsensusReference(const FormationGraph& g,
                                   int i,
                                   const std::vector<Eigen::Vector2d>& x_W,
                                   const std::vector<Eigen::Vector2d>& offsets_W,
                                   const Eigen::Vector2d& r_W);

enum class Shape { kLine, kColumn, kTriangle, kDiamond, kRectangle, kWedge };
const char* ToString(Shape shape);

/// The shape the thesis flies with n agents: 2 line, 3 triangle, 4 diamond, 5+ wedge.
Shape ShapeFor(int n);

/// Offsets of each agent from the leader (agent 0 at the origin) in the leader's frame
/// (x forward, y left), `separation_m` between neighbours.
std::vector<Eigen::Vector2d> ShapeOffsets(Shape shape, int n, double separation_m);

/// Smallest distance between any two of the points.
double MinimumSeparation(const std::vector<Eigen::Vector2d>& p);

struct SlidingModeParams {
  double lambda = 1.5;        ///< sliding surface s = de/dt + lambda e, 1/s
  double eta = 2.0;           ///< reaching gain, m/s^2 (eq. 4.13)
  double boundary_m_s = 0.5;  ///< boundary layer: sat(s / boundary) instead of sign(s)
  double max_accel_m_s2 = 5.0;
  bool IsValid(std::string* error) const;
};

/// Follower i's commanded horizontal acceleration (eq. 4.14 with the reaching term of 4.13):
/// e = (p_L + R(psi_L) d_i) - p_F, a = a_L + lambda de/dt + eta sat(s / boundary).
Eigen::Vector2d SlidingModeFormation(const Eigen::Vector2d& p_leader_W,
                                     const Eigen::Vector2d& v_leader_W,
                                     const Eigen::Vector2d& a_leader_W,
                                     double leader_yaw_rad,
                                     const Eigen::Vector2d& offset_L,
                                     const Eigen::Vector2d& p_follower_W,
                                     const Eigen::Vector2d& v_follower_W,
                                     const SlidingModeParams& params);

/// Eq. 4.10: the follower's actual offset from the leader in the leader's frame.
Eigen::Vector2d ActualOffset(const Eigen::Vector2d& p_leader_W,
                             double leader_yaw_rad,
                             const Eigen::Vector2d& p_follower_W);

}  // namespace swarm::control
