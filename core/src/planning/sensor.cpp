// Camera footprint, Table 5.1 rates and detection draws.
#include "swarm/planning/sensor.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace swarm::planning {
namespace {

struct Row {
  double h, alpha, beta;
};
// Thesis Table 5.1.
constexpr std::array<Row, 4> kTable = {{{50.0, 0.243599, 0.000000},
                                        {100.0, 0.028369, 0.000000},
                                        {150.0, 0.026099, 0.046211},
                                        {200.0, 0.001110, 0.046745}}};

// Where a ray from p along d meets the terrain: march, then bisect.
Eigen::Vector3d RayToGround(const Eigen::Vector3d& p,
                            const Eigen::Vector3d& d,
                            const physics::Terrain& terrain) {
  const double max_s = 5000.0, step = 2.0;
  double prev = 0.0;
  for (double s = step; s <= max_s; s += step) {
    const Eigen::Vector3d q = p + s * d;
    if (q.z() <= terrain.Height(q.head<2>())) {
      double lo = prev, hi = s;
      for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (lo + hi);
        const Eigen::Vector3d m = p + mid * d;
        (m.z() <= terrain.Height(m.head<2>()) ? hi : lo) = mid;
      }
      return p + hi * d;
    }
    prev = s;
  }
  return p + max_s * d;
}

}  // namespace

bool CameraParams::IsValid(std::string* error) const {
  if (fov_deg > 0.0 && fov_deg < 180.0) return true;
  if (error != nullptr)
    *error = "fov_deg must be in (0, 180) (got " + std::to_string(fov_deg) + ")";
  return false;
}

double CameraParams::SweepWidth(double h) const {
  return 2.0 * h * std::tan(0.5 * fov_deg * M_PI / 180.0);
}

Polygon Footprint(const CameraParams& camera,
                  const Eigen::Vector3d& p,
                  const Eigen::Quaterniond& q,
                  const physics::Terrain& terrain) {
  const double t = std::tan(0.5 * camera.fov_deg * M_PI / 180.0);
  Polygon out;
  // Corners in image order (counter-clockwise seen from above for a level camera).
  for (const auto& c : {Eigen::Vector2d(t, t), Eigen::Vector2d(-t, t), Eigen::Vector2d(-t, -t),
                        Eigen::Vector2d(t, -t)}) {
    const Eigen::Vector3d d = (q * Eigen::Vector3d(c.x(), c.y(), -1.0)).normalized();
    out.push_back(RayToGround(p, d, terrain).head<2>());
  }
  return out;
}

DetectionRates RatesAtHeight(double h) {
  DetectionRates r;
  if (h <= kTable.front().h || h >= kTable.back().h) {
    const Row& row = h <= kTable.front().h ? kTable.front() : kTable.back();
    r.alpha = row.alpha;
    r.beta = row.beta;
    r.clamped = h < kTable.front().h || h > kTable.back().h;
    return r;
  }
  for (size_t i = 0; i + 1 < kTable.size(); ++i) {
    if (h <= kTable[i + 1].h) {
      const double f = (h - kTable[i].h) / (kTable[i + 1].h - kTable[i].h);
      r.alpha = kTable[i].alpha + f * (kTable[i + 1].alpha - kTable[i].alpha);
      r.beta = kTable[i].beta + f * (kTable[i + 1].beta - kTable[i].beta);
      break;
    }
  }
  return r;
}

double PosteriorAfterDetection(double p, double alpha, double beta) {
  const double num = (1.0 - beta) * p;
  const double den = num + alpha * (1.0 - p);
  return den > 0.0 ? num / den : p;
}

double PosteriorAfterNoDetection(double p, double alpha, double beta) {
  const double num = beta * p;
  const double den = num + (1.0 - alpha) * (1.0 - p);
  return den > 0.0 ? num / den : p;
}

std::vector<Observation> Look(const Polygon& fp,
                              const std::vector<Eigen::Vector2d>& survivors,
                              const DetectionRates& rates,
                              double k,
                              std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double alpha = std::min(1.0, rates.alpha * k), beta = std::min(1.0, rates.beta * k);
  std::vector<Observation> out;
  for (size_t i = 0; i < survivors.size(); ++i) {
    if (Contains(fp, survivors[i]) && u(*rng) >= beta) {
      out.push_back({survivors[i], true, static_cast<int>(i)});
    }
  }
  if (u(*rng) < alpha) {
    // A false alarm somewhere in the footprint (rejection sampling in its bounds).
    const auto [lo, hi] = Bounds(fp);
    for (int tries = 0; tries < 100; ++tries) {
      const Eigen::Vector2d p(lo.x() + u(*rng) * (hi.x() - lo.x()),
                              lo.y() + u(*rng) * (hi.y() - lo.y()));
      if (Contains(fp, p)) {
        out.push_back({p, false, -1});
        break;
      }
    }
  }
  return out;
}

}  // namespace swarm::planning
