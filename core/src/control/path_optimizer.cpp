// Ceres path optimisation around planar obstacles.
#include "swarm/control/path_optimizer.hpp"

#include <algorithm>
#include <cmath>

#include <ceres/ceres.h>

namespace swarm::control {
namespace {

// Weighted length between two knots (eq. 3.27), smoothed at zero length.
class LengthResidual : public ceres::SizedCostFunction<1, 3, 3> {
 public:
  LengthResidual(const Eigen::Vector3d& w, double eps) : w_(w), eps2_(eps * eps) {}
  bool Evaluate(double const* const* x, double* residual, double** jacobians) const override {
    double d2 = eps2_;
    double delta[3];
    for (int k = 0; k < 3; ++k) {
      delta[k] = x[1][k] - x[0][k];
      d2 += w_(k) * delta[k] * delta[k];
    }
    residual[0] = std::pow(d2, 0.25);
    if (jacobians) {
      const double scale = 0.5 * std::pow(d2, -0.75);
      for (int k = 0; k < 3; ++k) {
        const double g = scale * w_(k) * delta[k];
        if (jacobians[0]) jacobians[0][k] = -g;
        if (jacobians[1]) jacobians[1][k] = g;
      }
    }
    return true;
  }

 private:
  Eigen::Vector3d w_;
  double eps2_;
};

struct Smoothness {
  explicit Smoothness(double w) : w_(w) {}
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = T(w_) * (a[k] - T(2) * b[k] + c[k]);
    return true;
  }
  double w_;
};

// Distance from a planar point to an obstacle surface, for any scalar (double or Jet).
template <typename T>
T SurfaceDistance(const Obstacle2D& o, const T& x, const T& y) {
  T nx, ny, inflate;
  if (o.kind == Obstacle2D::Kind::kCircle) {
    nx = T(o.center_W.x());
    ny = T(o.center_W.y());
    inflate = T(o.radius_m);
  } else {
    const double abx = o.to_W.x() - o.from_W.x(), aby = o.to_W.y() - o.from_W.y();
    const double len2 = abx * abx + aby * aby;
    T s = ((x - T(o.from_W.x())) * T(abx) + (y - T(o.from_W.y())) * T(aby)) / T(len2);
    if (s < T(0)) s = T(0);
    if (s > T(1)) s = T(1);
    nx = T(o.from_W.x()) + s * T(abx);
    ny = T(o.from_W.y()) + s * T(aby);
    inflate = T(o.half_thickness_m);
  }
  const T dx = x - nx, dy = y - ny;
  return ceres::sqrt(dx * dx + dy * dy + T(1e-12)) - inflate;
}

// Clearance penalty at one knot or at the midpoint of two.
struct ClearancePenalty {
  ClearancePenalty(const Obstacle2D& o, double clearance, double w)
      : o_(o), clearance_(clearance), w_(w) {}
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T x = T(0.5) * (a[0] + b[0]), y = T(0.5) * (a[1] + b[1]);
    const T gap = T(clearance_) - SurfaceDistance(o_, x, y);
    r[0] = gap > T(0) ? T(w_) * gap : T(0);
    return true;
  }
  // At a knot itself.
  template <typename T>
  bool operator()(const T* a, T* r) const {
    const T gap = T(clearance_) - SurfaceDistance(o_, a[0], a[1]);
    r[0] = gap > T(0) ? T(w_) * gap : T(0);
    return true;
  }
  Obstacle2D o_;
  double clearance_, w_;
};

struct SpeedPenalty {
  SpeedPenalty(double h, double vmax, double w) : h_(h), vmax_(vmax), w_(w) {}
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    T s2 = T(1e-12);
    for (int k = 0; k < 3; ++k) s2 += (b[k] - a[k]) * (b[k] - a[k]);
    const T over = ceres::sqrt(s2) / T(h_) - T(vmax_);
    r[0] = over > T(0) ? T(w_) * over : T(0);
    return true;
  }
  double h_, vmax_, w_;
};

struct AccelPenalty {
  AccelPenalty(double h, double amax, double w) : h_(h), amax_(amax), w_(w) {}
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    T s2 = T(1e-12);
    for (int k = 0; k < 3; ++k) {
      const T d = a[k] - T(2) * b[k] + c[k];
      s2 += d * d;
    }
    const T over = ceres::sqrt(s2) / T(h_ * h_) - T(amax_);
    r[0] = over > T(0) ? T(w_) * over : T(0);
    return true;
  }
  double h_, amax_, w_;
};

double PolylineClearance(const std::vector<Eigen::Vector3d>& pts,
                         const std::vector<Obstacle2D>& obstacles) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    for (int k = 0; k <= 10; ++k) {
      const Eigen::Vector3d p = pts[i] + (pts[i + 1] - pts[i]) * (k / 10.0);
      best = std::min(best, Clearance(obstacles, p.head<2>()));
    }
  }
  return best;
}

bool SegmentClear(const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b,
                  const std::vector<Obstacle2D>& obstacles,
                  double clearance) {
  const int samples = std::max(2, static_cast<int>((b - a).norm() / 0.1));
  for (int k = 0; k <= samples; ++k) {
    if (Clearance(obstacles, a + (b - a) * (static_cast<double>(k) / samples)) < clearance) {
      return false;
    }
  }
  return true;
}

// The shortest polyline through a visibility graph of points around the obstacles: a start
// in the right homotopy class, which a local optimiser cannot find by itself past a wall.
std::vector<Eigen::Vector2d> VisibilityRoute(const Eigen::Vector2d& start,
                                             const Eigen::Vector2d& goal,
                                             const std::vector<Obstacle2D>& obstacles,
                                             double clearance) {
  std::vector<Eigen::Vector2d> nodes = {start, goal};
  const double margin = 1.3 * clearance + 0.1;
  for (const auto& o : obstacles) {
    if (o.kind == Obstacle2D::Kind::kCircle) {
      // Eight points on a circle whose inscribed octagon keeps the margin.
      const double r = (o.radius_m + margin) / std::cos(M_PI / 8.0);
      for (int k = 0; k < 8; ++k) {
        const double a = k * M_PI / 4.0;
        nodes.push_back(o.center_W + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
    } else {
      const Eigen::Vector2d u = (o.to_W - o.from_W).normalized();
      const Eigen::Vector2d n(-u.y(), u.x());
      const double d = o.half_thickness_m + margin;
      for (const Eigen::Vector2d& end : {o.from_W, o.to_W}) {
        const Eigen::Vector2d out = end == o.from_W ? Eigen::Vector2d(-u) : u;
        nodes.push_back(end + d * (out + n));
        nodes.push_back(end + d * (out - n));
      }
    }
  }
  const size_t m = nodes.size();
  std::vector<double> dist(m, std::numeric_limits<double>::infinity());
  std::vector<int> prev(m, -1);
  std::vector<bool> done(m, false);
  dist[0] = 0.0;
  for (size_t iter = 0; iter < m; ++iter) {  // Dijkstra on a small dense graph
    int u = -1;
    for (size_t i = 0; i < m; ++i) {
      if (!done[i] && (u < 0 || dist[i] < dist[u])) u = static_cast<int>(i);
    }
    if (u < 0 || !std::isfinite(dist[u])) break;
    done[u] = true;
    if (u == 1) break;
    for (size_t v = 0; v < m; ++v) {
      if (done[v]) continue;
      const double w = (nodes[v] - nodes[u]).norm();
      if (dist[u] + w < dist[v] && SegmentClear(nodes[u], nodes[v], obstacles, clearance)) {
        dist[v] = dist[u] + w;
        prev[v] = u;
      }
    }
  }
  if (prev[1] < 0) return {start, goal};
  std::vector<Eigen::Vector2d> route;
  for (int v = 1; v >= 0; v = prev[v]) route.insert(route.begin(), nodes[v]);
  return route;
}

// n points evenly spaced along a polyline.
std::vector<Eigen::Vector2d> Resample(const std::vector<Eigen::Vector2d>& route, int n) {
  std::vector<double> along = {0.0};
  for (size_t i = 1; i < route.size(); ++i)
    along.push_back(along.back() + (route[i] - route[i - 1]).norm());
  std::vector<Eigen::Vector2d> out;
  size_t seg = 1;
  for (int k = 0; k < n; ++k) {
    const double s = along.back() * k / (n - 1);
    while (seg + 1 < route.size() && along[seg] < s) ++seg;
    const double len = along[seg] - along[seg - 1];
    const double f = len > 0.0 ? (s - along[seg - 1]) / len : 0.0;
    out.push_back(route[seg - 1] + std::clamp(f, 0.0, 1.0) * (route[seg] - route[seg - 1]));
  }
  return out;
}

}  // namespace

namespace internal {
ceres::CostFunction* NewLengthResidual(const Eigen::Vector3d& weights, double eps_m) {
  return new LengthResidual(weights, eps_m);
}
}  // namespace internal

bool PathOptimizerParams::IsValid(std::string* error) const {
  if (knots < 3 || knots > 2000 || !(clearance_m >= 0.0) || !(cruise_speed_m_s > 0.0) ||
      !(length_weights.array() > 0.0).all() || max_iterations < 1) {
    if (error) *error = "path optimiser: 3-2000 knots, positive weights and speed";
    return false;
  }
  return limits.IsValid(error);
}

PathResult OptimizePath(const Eigen::Vector3d& start,
                        const Eigen::Vector3d& goal,
                        const std::vector<Obstacle2D>& obstacles,
                        const PathOptimizerParams& p) {
  PathResult out;
  if (!p.IsValid(&out.message)) return out;
  const int n = p.knots;
  // Start from the shortest route of a visibility graph around the obstacles, heights
  // interpolated from start to goal.
  const Eigen::Vector3d along = goal - start;
  const std::vector<Eigen::Vector2d> start_route =
      Resample(VisibilityRoute(start.head<2>(), goal.head<2>(), obstacles, p.clearance_m), n);
  std::vector<Eigen::Vector3d> x(n);
  double route_length = 0.0;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    x[i] = Eigen::Vector3d(start_route[i].x(), start_route[i].y(), start.z() + s * along.z());
    if (i > 0) route_length += (x[i] - x[i - 1]).norm();
  }
  const double duration = 1.3 * route_length / p.cruise_speed_m_s;
  const double h = duration / (n - 1);

  ceres::Problem problem;
  for (int i = 0; i + 1 < n; ++i) {
    problem.AddResidualBlock(internal::NewLengthResidual(p.length_weights, 1e-3), nullptr,
                             x[i].data(), x[i + 1].data());
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SpeedPenalty, 1, 3, 3>(
                                 new SpeedPenalty(h, p.limits.max_speed_m_s, p.limit_weight)),
                             nullptr, x[i].data(), x[i + 1].data());
    for (const auto& o : obstacles) {
      // At the midpoint to the next knot (the knots themselves below).
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<ClearancePenalty, 1, 3, 3>(
              new ClearancePenalty(o, p.clearance_m, std::sqrt(p.obstacle_weight))),
          nullptr, x[i].data(), x[i + 1].data());
    }
  }
  for (int i = 1; i + 1 < n; ++i) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Smoothness, 3, 3, 3, 3>(
                                 new Smoothness(std::sqrt(p.smoothness_weight))),
                             nullptr, x[i - 1].data(), x[i].data(), x[i + 1].data());
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<AccelPenalty, 1, 3, 3, 3>(
                                 new AccelPenalty(h, p.limits.max_accel_m_s2, p.limit_weight)),
                             nullptr, x[i - 1].data(), x[i].data(), x[i + 1].data());
    for (const auto& o : obstacles) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<ClearancePenalty, 1, 3>(
              new ClearancePenalty(o, p.clearance_m, std::sqrt(p.obstacle_weight))),
          nullptr, x[i].data());
    }
  }
  problem.SetParameterBlockConstant(x.front().data());
  problem.SetParameterBlockConstant(x.back().data());

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = p.max_iterations;
  options.num_threads = 1;  // deterministic
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  out.knots_W = x;
  out.iterations = static_cast<int>(summary.iterations.size());
  for (int i = 0; i + 1 < n; ++i) out.length_m += (x[i + 1] - x[i]).norm();
  out.min_clearance_m =
      obstacles.empty() ? std::numeric_limits<double>::infinity() : PolylineClearance(x, obstacles);
  out.ok = summary.IsSolutionUsable() && out.min_clearance_m >= p.clearance_m - 0.01;
  out.message = out.ok ? "ok"
                       : "path not clear: min clearance " + std::to_string(out.min_clearance_m) +
                             " m (" + summary.message + ")";
  return out;
}

bool PlanAroundObstacles(const Eigen::Vector3d& start,
                         const Eigen::Vector3d& goal,
                         const std::vector<Obstacle2D>& obstacles,
                         const PathOptimizerParams& params,
                         PolynomialTrajectory* trajectory,
                         PathResult* path,
                         std::string* error) {
  *path = OptimizePath(start, goal, obstacles, params);
  if (!path->ok) {
    if (error) *error = path->message;
    return false;
  }
  // Every fourth knot keeps the shape; fewer segments keep the snap low.
  std::vector<Eigen::Vector3d> via;
  for (size_t i = 0; i < path->knots_W.size(); i += 4) via.push_back(path->knots_W[i]);
  if ((via.back() - path->knots_W.back()).norm() > 1e-9) via.push_back(path->knots_W.back());
  if (!PolynomialTrajectory::MinimumSnap(via, params.limits, 0.0, trajectory, error)) return false;
  double clearance = std::numeric_limits<double>::infinity();
  for (double t = 0.0; t <= trajectory->duration_s(); t += 0.01) {
    clearance = std::min(clearance, Clearance(obstacles, trajectory->Evaluate(t).p_W.head<2>()));
  }
  // The polynomial may round corners slightly; half the required clearance must remain.
  if (clearance < 0.5 * params.clearance_m) {
    if (error) *error = "smoothed trajectory comes within " + std::to_string(clearance) + " m";
    return false;
  }
  return true;
}

}  // namespace swarm::control
