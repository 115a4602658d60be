// An agent's survivor detections: candidates from its camera's looks, confirmed by Bayes
// updates with each look's false-alarm and missed-detection rates; one report per survivor (a
// survivor in a live peer's cells is that peer's to report first); the reports heard from
// others, their acknowledgements by the ground station, and what is said again.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/brain/io.hpp"
#include "swarm/physics/terrain.hpp"
#include "swarm/planning/geometry.hpp"
#include "swarm/planning/sensor.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::brain {

struct DetectionParams {
  double prior = 0.1;               ///< P(survivor) of a first sighting
  double confirm_posterior = 0.95;  ///< a candidate is reported above this
  double association_m = 15.0;      ///< sightings this close are one candidate
  int min_sightings = 3;            ///< and it must have been seen this often
  /// Others report a survivor in a live owner's cells only if the owner has not within this
  /// time (protocol s).
  double defer_to_owner_s = 2.0;
  bool IsValid(std::string* error) const;
};

/// Where the desk is, when it is asked to act: the times, whether this agent leads (a leader
/// relays what it reports), and who owns the place of a survivor.
struct DeskContext {
  double t = 0.0;  ///< mission time
  double p = 0.0;  ///< protocol time
  bool leader = false;
  /// The live peer whose cells hold this place (its report is awaited), or kNoAgent.
  std::function<types::AgentId(const Eigen::Vector2d& p_W)> live_owner;
};

class DetectionDesk {
 public:
  /// @throws std::invalid_argument if `params` is not valid.
  DetectionDesk(types::AgentId self,
                std::uint32_t incarnation,
                const DetectionParams& params,
                physics::Terrain terrain);

  /// One camera look: sightings pair with candidates, the rest start candidates, candidates in
  /// view not sighted weaken; then the confirmed ones are reported.
  void OnLook(const planning::Polygon& footprint_W,
              const std::vector<planning::Observation>& seen,
              const planning::DetectionRates& rates,
              const DeskContext& at,
              EventLog* events,
              Outbox* out);
  /// Reports the confirmed candidates whose owner has had its time (also at protocol rate).
  void Confirm(const DeskContext& at, EventLog* events, Outbox* out);
  /// A report heard (kept as its reporter sent it, relay cleared).
  void OnDetection(const types::Detection& d);
  void OnAck(const types::DetectionAck& a) { acked_.insert(a.detection_id); }
  /// Whether a reporter is gone (lost or failed): its reports are answered for by whoever
  /// holds them.
  using Gone = std::function<bool(types::AgentId)>;
  /// What is said again: unacknowledged reports, or with `all` every one; a leader relays
  /// every report it knows, another agent its own and the unacknowledged ones of reporters
  /// `gone` (a searcher killed 2.6 s after its report reached one peer, the leader and the
  /// ground station missing it: that peer, never leader, kept it to itself; campaign seed
  /// 7968).
  void Republish(bool all, bool leader, const Gone& gone, Outbox* out) const;
  /// Reports not yet acknowledged that this agent answers for (a leader: all it knows).
  std::uint32_t Unacked(bool leader, const Gone& gone) const;
  const std::map<std::uint64_t, types::Detection>& detections() const { return detections_; }

 private:
  struct Candidate {
    Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
    double posterior = 0.0;
    std::uint32_t looks = 0;
    int sightings = 0;
    bool reported = false;
    std::optional<double> deferred_p;  // confirmed, waiting for the cell owner's report
  };
  void Sighted(Candidate* c,
               const Eigen::Vector2d& p_W,
               const planning::DetectionRates& rates,
               double t,
               EventLog* events,
               Outbox* out);
  /// Whether a report already made (ours or another agent's) accounts for candidate c.
  bool Explained(const Candidate& c) const;
  void Report(const Candidate& c, const DeskContext& at, EventLog* events, Outbox* out);
  types::Detection Relayed(types::Detection d) const;

  types::AgentId self_;
  std::uint32_t incarnation_;
  DetectionParams params_;
  physics::Terrain terrain_;
  std::vector<Candidate> candidates_;
  std::map<std::uint64_t, types::Detection> detections_;
  std::set<std::uint64_t> acked_;
  std::uint32_t counter_ = 0;
};

}  // namespace swarm::brain
