// Terrain as a sum of Gaussian peaks (thesis eq. 5.2), with height and gradient queries.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace swarm::physics {

/// One peak: height_m * exp(-((x - cx) / width_x_m)^2 - ((y - cy) / width_y_m)^2).
struct TerrainPeak {
  Eigen::Vector2d center_W = Eigen::Vector2d::Zero();
  double height_m = 0.0;
  double width_x_m = 1.0;
  double width_y_m = 1.0;
};

/// Ground height z(x, y) in the world frame (ENU); flat ground at z = 0 without peaks.
class Terrain {
 public:
  Terrain() = default;
  explicit Terrain(std::vector<TerrainPeak> peaks) : peaks_(std::move(peaks)) {}

  /// Ground height at (x, y), metres.
  double Height(const Eigen::Vector2d& p_W) const;
  /// Gradient (dz/dx, dz/dy) at (x, y).
  Eigen::Vector2d Gradient(const Eigen::Vector2d& p_W) const;
  /// Upward unit normal at (x, y).
  Eigen::Vector3d Normal(const Eigen::Vector2d& p_W) const;
  /// Highest ground over the whole terrain (the tallest summit, or 0).
  double MaxHeight() const;

  const std::vector<TerrainPeak>& peaks() const { return peaks_; }

 private:
  std::vector<TerrainPeak> peaks_;
};

}  // namespace swarm::physics
