// The searchers' camera: its footprint on the terrain, the false-alarm and missed-detection
// rates of thesis Table 5.1 by height, seeded detection draws, and Bayes confirmation.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "swarm/physics/terrain.hpp"
#include "swarm/planning/geometry.hpp"

namespace swarm::planning {

/// A downward camera with a square field of view (full angle); 60 degrees is typical of the
/// wide lenses of SAR quadrotors (the thesis does not give one).
struct CameraParams {
  double fov_deg = 60.0;
  /// Ground width seen from height h at nadir over flat ground: the sweep width W.
  double SweepWidth(double height_m) const;
  bool IsValid(std::string* error) const;  ///< fov_deg in (0, 180)
};

/// The four corners where the image's corner rays meet the terrain (counter-clockwise), for a
/// camera at p_W looking along -z_B. Rays that do not reach the ground within 5 km are cut there.
Polygon Footprint(const CameraParams& camera,
                  const Eigen::Vector3d& p_W,
                  const Eigen::Quaterniond& q_WB,
                  const physics::Terrain& terrain);

struct DetectionRates {
  double alpha = 0.0;    ///< false alarm probability per look
  double beta = 0.0;     ///< missed detection probability per look
  bool clamped = false;  ///< the height was outside the table: its nearest row was used
};

/// Table 5.1 interpolated linearly in height (50, 100, 150, 200 m), clamped outside.
DetectionRates RatesAtHeight(double height_agl_m);

/// Bayes update of the probability that a survivor is at a place, after one look.
double PosteriorAfterDetection(double prior, double alpha, double beta);
double PosteriorAfterNoDetection(double prior, double alpha, double beta);

struct Observation {
  Eigen::Vector2d p_W;
  bool true_survivor;  ///< simulation ground truth, for scoring only
  int survivor_index;  ///< -1 for a false alarm
};

/// One look: every survivor inside the footprint is seen with probability 1 - beta; with
/// probability alpha the look also reports a false alarm at a random point of the footprint.
/// `noise_multiplier` (a sensor fault) scales alpha and beta, capped at 1.
std::vector<Observation> Look(const Polygon& footprint,
                              const std::vector<Eigen::Vector2d>& survivors_W,
                              const DetectionRates& rates,
                              double noise_multiplier,
                              std::mt19937_64* rng);

}  // namespace swarm::planning
