// Trajectory optimisation in the flat-output space (thesis eq. 3.26-3.27) with Ceres: a path of
// knots from a start to a goal minimising the weighted length of eq. 3.27 plus smoothness,
// with obstacle clearance and speed/acceleration limits as penalties, both ends fixed.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/control/obstacles.hpp"
#include "swarm/control/trajectory.hpp"

namespace ceres {
class CostFunction;
}

namespace swarm::control {

struct PathOptimizerParams {
  int knots = 40;                                            ///< including both ends
  Eigen::Vector3d length_weights = Eigen::Vector3d::Ones();  ///< P1, P2, P3 of eq. 3.27
  double smoothness_weight = 1.0;
  double clearance_m = 1.0;  ///< required distance from every obstacle surface
  double obstacle_weight = 1e4;
  double cruise_speed_m_s = 3.0;  ///< sets the duration used by the limit penalties
  TrajectoryLimits limits;
  double limit_weight = 100.0;
  int max_iterations = 200;

  bool IsValid(std::string* error) const;
};

struct PathResult {
  bool ok = false;  ///< converged and clear of every obstacle by clearance_m (to 1 cm)
  std::vector<Eigen::Vector3d> knots_W;
  double length_m = 0.0;
  double min_clearance_m = 0.0;  ///< along the polyline, densely sampled
  int iterations = 0;
  std::string message;
};

/// Optimises a path from start to goal around the obstacles (planar, at the start's height
/// band: z is optimised too, but obstacles are vertical and infinitely tall).
PathResult OptimizePath(const Eigen::Vector3d& start_W,
                        const Eigen::Vector3d& goal_W,
                        const std::vector<Obstacle2D>& obstacles,
                        const PathOptimizerParams& params);

/// The optimised path made flyable: a minimum-snap trajectory through every few knots,
/// checked for clearance again. Returns false with *error if either step fails.
bool PlanAroundObstacles(const Eigen::Vector3d& start_W,
                         const Eigen::Vector3d& goal_W,
                         const std::vector<Obstacle2D>& obstacles,
                         const PathOptimizerParams& params,
                         PolynomialTrajectory* trajectory,
                         PathResult* path,
                         std::string* error);

namespace internal {
/// The analytic eq. 3.27 residual between consecutive knots, (d_P^2 + eps^2)^(1/4) so that its
/// square sums to the weighted length; exposed for its Jacobian test.
ceres::CostFunction* NewLengthResidual(const Eigen::Vector3d& weights, double eps_m);
}  // namespace internal

}  // namespace swarm::control
