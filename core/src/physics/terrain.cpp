// Gaussian-peak terrain.
#include "swarm/physics/terrain.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::physics {

double Terrain::Height(const Eigen::Vector2d& p) const {
  double z = 0.0;
  for (const auto& k : peaks_) {
    const double dx = (p.x() - k.center_W.x()) / k.width_x_m;
    const double dy = (p.y() - k.center_W.y()) / k.width_y_m;
    z += k.height_m * std::exp(-dx * dx - dy * dy);
  }
  return z;
}

Eigen::Vector2d Terrain::Gradient(const Eigen::Vector2d& p) const {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  for (const auto& k : peaks_) {
    const double dx = (p.x() - k.center_W.x()) / k.width_x_m;
    const double dy = (p.y() - k.center_W.y()) / k.width_y_m;
    const double h = k.height_m * std::exp(-dx * dx - dy * dy);
    // d/dx of exp(-(x-c)^2/w^2) is -2 (x-c)/w^2 times the same exponential.
    g.x() += -2.0 * dx / k.width_x_m * h;
    g.y() += -2.0 * dy / k.width_y_m * h;
  }
  return g;
}

Eigen::Vector3d Terrain::Normal(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d g = Gradient(p);
  return Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
}

double Terrain::MaxHeight() const {
  // Peaks may overlap, so the summit of the sum is searched near each peak's centre.
  double best = 0.0;
  for (const auto& k : peaks_) best = std::max(best, Height(k.center_W));
  return best;
}

}  // namespace swarm::physics
