// Turns flown at speed: the shortest path of bounded curvature between two headed points
// (Dubins 1957; the six words LSL, RSR, LSR, RSL, RLR, LRL of Shkel & Lumelsky 2001), and a
// sweep's tracks joined by such turns, so that a searcher holds its speed from one track to
// the next instead of stopping at every corner. Pure.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "swarm/planning/patterns.hpp"

namespace swarm::planning {

/// A point with a heading (radians from +x, counter-clockwise).
struct Pose2 {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
};

/// The shortest path of curvature at most 1 / radius_m from one pose to another: three pieces,
/// each a left arc, a straight or a right arc ('L', 'S', 'R'), with their lengths in metres.
struct DubinsPath {
  std::array<char, 3> word = {'S', 'S', 'S'};
  std::array<double, 3> length_m = {0.0, 0.0, 0.0};
  double radius_m = 0.0;
  double Length() const { return length_m[0] + length_m[1] + length_m[2]; }
};

/// The shortest of the six Dubins words from `from` to `to` for the turn radius.
/// @throws std::invalid_argument if radius_m is not positive and finite.
DubinsPath ShortestDubins(const Pose2& from, const Pose2& to, double radius_m);

/// The pose reached `s_m` along `path` from `from` (clamped to the path's length).
Pose2 DubinsPoseAt(const Pose2& from, const DubinsPath& path, double s_m);

/// Points along `path` from `from` to its end, both included: its straight as one segment, its
/// arcs every `max_turn_rad` of heading at most (each chord turns by no more than that).
Path SampleDubins(const Pose2& from, const DubinsPath& path, double max_turn_rad);

struct TurnParams {
  double radius_m = 0.0;  ///< the turn radius; 0: corners flown as they are
  /// Each track flown on this far past its end (and from this far before its start) when a
  /// turn joins it to the next: the last row of cells before the turn is seen by a whole
  /// footprint on the straight, not only the outer corner of a turn.
  double overrun_m = 0.0;
  double max_turn_rad = 10.0 * M_PI / 180;  ///< heading change per sampled chord of a turn
  bool IsValid(std::string* error) const;
};

/// A sweep (tracks as pairs of points: track k from sweep[2k] to sweep[2k + 1], as the
/// parallel-track patterns give them) with each track joined to the next by the shortest turn
/// of the radius, leaving along the first track's heading and arriving along the next one's,
/// each track flown `overrun_m` past its ends where a turn joins it. Every track is kept whole,
/// so what the tracks see is seen; the turns lie beyond the tracks' ends (overrun plus a
/// radius at most). Pieces of one line are joined straight. A radius of 0 gives the sweep back
/// as it is.
/// @throws std::invalid_argument if `params` is not valid.
Path JoinTracks(const Path& sweep, const TurnParams& params);

/// A polyline with each corner flown as an arc of the radius tangent to both legs (it starts
/// `r tan(θ/2)` before the corner, θ the heading change), so that a pattern of corners (an
/// expanding square) is flown at speed instead of stopping at each. Where two legs are too
/// short for the arcs, the tangent length is cut to half of the shorter, and the radius with
/// it. The end points are kept; the arcs are sampled every `max_turn_rad` of heading at most.
/// The arcs pass a corner `r (1 / cos(θ/2) - 1)` inside it (8.3 m for 20 m at 90°, 8.4 m as
/// sampled): what the footprint misses there is left to a sweep of the cells left.
/// `overrun_m` is not used.
/// A radius of 0 gives the path back as it is.
/// @throws std::invalid_argument if `params` is not valid.
Path FilletCorners(const Path& path, const TurnParams& params);

}  // namespace swarm::planning
