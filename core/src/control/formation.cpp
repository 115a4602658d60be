// Formation graphs, consensus references, shapes and the sliding-mode formation law.
#include "swarm/control/formation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>
#include <Eigen/SVD>

namespace swarm::control {

Eigen::MatrixXd FormationGraph::Degree() const { return adjacency.rowwise().sum().asDiagonal(); }
Eigen::MatrixXd FormationGraph::Laplacian() const { return Degree() - adjacency; }
Eigen::MatrixXd FormationGraph::Interaction() const {
  return Laplacian() + Eigen::MatrixXd(leaders.asDiagonal());
}
Eigen::MatrixXd FormationGraph::NormalisedInteraction() const {
  const Eigen::VectorXd d = adjacency.rowwise().sum() + leaders;
  return d.cwiseInverse().asDiagonal() * Interaction();
}

bool FormationGraph::Connected() const {
  const int n = static_cast<int>(adjacency.rows());
  if (n == 0) return false;
  std::vector<bool> seen(n, false);
  std::vector<int> stack = {0};
  seen[0] = true;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    for (int j = 0; j < n; ++j) {
      if (adjacency(i, j) > 0 && !seen[j]) {
        seen[j] = true;
        stack.push_back(j);
      }
    }
  }
  return std::all_of(seen.begin(), seen.end(), [](bool b) { return b; });
}

bool FormationGraph::Invertible() const {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Interaction());
  return svd.singularValues().minCoeff() > 1e-9;
}

FormationGraph FormationGraph::Complete(int n) {
  FormationGraph g;
  g.adjacency = Eigen::MatrixXd::Ones(n, n) - Eigen::MatrixXd::Identity(n, n);
  g.leaders = Eigen::VectorXd::Zero(n);
  g.leaders(0) = 1.0;
  return g;
}

FormationGraph FormationGraph::Chain(int n) {
  FormationGraph g;
  g.adjacency = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) {
    g.adjacency(0, i) = g.adjacency(i, 0) = 1.0;
    if (i + 1 < n) g.adjacency(i, i + 1) = g.adjacency(i + 1, i) = 1.0;
  }
  g.leaders = Eigen::VectorXd::Zero(n);
  g.leaders(0) = 1.0;
  return g;
}

Eigen::Vector2d ConsensusReference(const FormationGraph& g,
                                   int i,
                                   const std::vector<Eigen::Vector2d>& x,
                                   const std::vector<Eigen::Vector2d>& d,
                                   const Eigen::Vector2d& r) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int j = 0; j < static_cast<int>(x.size()); ++j) {
    if (g.adjacency(i, j) <= 0) continue;
    sum += x[j] + (d[i] - d[j]);  // d_ij = d_i0 - d_j0
    ++count;
  }
  if (g.leaders(i) > 0) {
    sum += r + d[i];
    ++count;
  }
  return count > 0 ? Eigen::Vector2d(sum / count) : x[i];
}

const char* ToString(Shape s) {
  switch (s) {
    case Shape::kLine:
      return "line";
    case Shape::kColumn:
      return "column";
    case Shape::kTriangle:
      return "triangle";
    case Shape::kDiamond:
      return "diamond";
    case Shape::kRectangle:
      return "rectangle";
    case Shape::kWedge:
      return "wedge";
  }
  return "?";
}

Shape ShapeFor(int n) {
  if (n <= 2) return Shape::kLine;
  if (n == 3) return Shape::kTriangle;
  if (n == 4) return Shape::kDiamond;
  return Shape::kWedge;
}

std::vector<Eigen::Vector2d> ShapeOffsets(Shape shape, int n, double s) {
  std::vector<Eigen::Vector2d> out = {Eigen::Vector2d::Zero()};
  const double h = s * std::sqrt(3.0) / 2.0;
  switch (shape) {
    case Shape::kLine:  // abreast, alternating left and right
      for (int i = 1; i < n; ++i) out.emplace_back(0.0, ((i + 1) / 2) * s * (i % 2 ? 1 : -1));
      break;
    case Shape::kColumn:  // in file behind the leader
      for (int i = 1; i < n; ++i) out.emplace_back(-i * s, 0.0);
      break;
    case Shape::kTriangle:  // the two followers behind, s from the leader and each other
      out.emplace_back(-h, 0.5 * s);
      out.emplace_back(-h, -0.5 * s);
      break;
    case Shape::kDiamond:  // thesis scenario 1: left, behind, right (offsets (-2,-2),(0,-4),(2,-2)
                           // scaled)
      out.emplace_back(-s / std::sqrt(2.0), s / std::sqrt(2.0));
      out.emplace_back(-s * std::sqrt(2.0), 0.0);
      out.emplace_back(-s / std::sqrt(2.0), -s / std::sqrt(2.0));
      break;
    case Shape::kRectangle:  // two abreast per row
      for (int i = 1; i < n; ++i) out.emplace_back(-(i / 2) * s, (i % 2) ? -s : 0.0);
      break;
    case Shape::kWedge:  // a V opening backwards
      for (int i = 1; i < n; ++i) {
        const int rank = (i + 1) / 2;
        out.emplace_back(-rank * h, rank * 0.5 * s * (i % 2 ? 1 : -1) * 2.0);
      }
      break;
  }
  out.resize(static_cast<size_t>(n), Eigen::Vector2d::Zero());
  return out;
}

double MinimumSeparation(const std::vector<Eigen::Vector2d>& p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < p.size(); ++i) {
    for (size_t j = i + 1; j < p.size(); ++j) best = std::min(best, (p[i] - p[j]).norm());
  }
  return best;
}

bool SlidingModeParams::IsValid(std::string* error) const {
  if (!(lambda > 0.0) || !(eta > 0.0) || !(boundary_m_s > 0.0) || !(max_accel_m_s2 > 0.0)) {
    if (error) *error = "sliding mode: lambda, eta, boundary and limit must be positive";
    return false;
  }
  return true;
}

Eigen::Vector2d ActualOffset(const Eigen::Vector2d& pl, double psi, const Eigen::Vector2d& pf) {
  // Eq. 4.10 as printed measures the leader from the follower with a mirrored y; this is the
  // follower's position in the leader's frame (x forward, y left).
  const Eigen::Vector2d d = pf - pl;
  return {std::cos(psi) * d.x() + std::sin(psi) * d.y(),
          -std::sin(psi) * d.x() + std::cos(psi) * d.y()};
}

Eigen::Vector2d SlidingModeFormation(const Eigen::Vector2d& pl,
                                     const Eigen::Vector2d& vl,
                                     const Eigen::Vector2d& al,
                                     double psi,
                                     const Eigen::Vector2d& offset,
                                     const Eigen::Vector2d& pf,
                                     const Eigen::Vector2d& vf,
                                     const SlidingModeParams& p) {
  const Eigen::Matrix2d R =
      (Eigen::Matrix2d() << std::cos(psi), -std::sin(psi), std::sin(psi), std::cos(psi)).finished();
  const Eigen::Vector2d e = pl + R * offset - pf;
  const Eigen::Vector2d de = vl - vf;  // the offset turns with the leader: slow yaw assumed
  const Eigen::Vector2d s = de + p.lambda * e;
  Eigen::Vector2d sat = s / p.boundary_m_s;
  for (int k = 0; k < 2; ++k) sat(k) = std::clamp(sat(k), -1.0, 1.0);
  Eigen::Vector2d a = al + p.lambda * de + p.eta * sat;
  const double n = a.norm();
  if (n > p.max_accel_m_s2) a *= p.max_accel_m_s2 / n;
  return a;
}

}  // namespace swarm::control
