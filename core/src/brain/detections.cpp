// An agent's survivor detections: candidates, confirmation, reports and acknowledgements.
#include "swarm/brain/detections.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace swarm::brain {

bool DetectionParams::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!(prior > 0.0 && prior < 1.0)) return fail("detection_prior must be in (0, 1)");
  if (!(confirm_posterior > prior && confirm_posterior < 1.0)) {
    return fail("confirm_posterior must be in (detection_prior, 1)");
  }
  if (!(association_m > 0.0)) return fail("association_m must be positive");
  // The coverage grid counts a place seen once that many detections are likely (at most 16).
  if (min_sightings < 1 || min_sightings > 16) return fail("min_sightings must be in [1, 16]");
  if (!(defer_to_owner_s >= 0.0)) return fail("defer_to_owner_s must not be negative");
  return true;
}

DetectionDesk::DetectionDesk(types::AgentId self,
                             std::uint32_t incarnation,
                             const DetectionParams& params,
                             physics::Terrain terrain)
    : self_(self), incarnation_(incarnation), params_(params), terrain_(std::move(terrain)) {
  std::string error;
  if (!params_.IsValid(&error)) throw std::invalid_argument("detections: " + error);
}

types::Detection DetectionDesk::Relayed(types::Detection d) const {
  d.relay_id = self_;
  return d;
}

void DetectionDesk::OnDetection(const types::Detection& d) {
  auto& slot = detections_[d.detection_id];
  if (slot.detection_id == 0) {
    slot = d;
    slot.relay_id = types::kNoAgent;
  }
}

void DetectionDesk::Sighted(Candidate* c,
                            const Eigen::Vector2d& p_W,
                            const planning::DetectionRates& rates,
                            double t,
                            EventLog* events,
                            Outbox* out) {
  c->p_W = (c->p_W * c->sightings + p_W) / (c->sightings + 1);
  ++c->sightings;
  ++c->looks;
  c->posterior = planning::PosteriorAfterDetection(c->posterior, rates.alpha, rates.beta);
  if (c->sightings == 2 && !c->reported) {
    // A second sighting: worth the operator's eye, not yet a report.
    events
        ->Emit(out, t, types::Severity::kInfo, "candidate",
               "agent " + std::to_string(self_) + " sighted a possible survivor near (" +
                   std::to_string(std::lround(c->p_W.x())) + ", " +
                   std::to_string(std::lround(c->p_W.y())) +
                   "), P = " + std::to_string(c->posterior).substr(0, 4))
        .p_W = Eigen::Vector3d(c->p_W.x(), c->p_W.y(), terrain_.Height(c->p_W));
  }
}

void DetectionDesk::OnLook(const planning::Polygon& fp,
                           const std::vector<planning::Observation>& seen,
                           const planning::DetectionRates& rates,
                           const DeskContext& at,
                           EventLog* events,
                           Outbox* out) {
  // Sightings pair with candidates nearest first, one each (two sightings in one look are two
  // survivors, however close); the rest start candidates. Candidates in view that were not
  // sighted weaken: Bayes with the look's false-alarm and missed-detection rates.
  std::vector<std::tuple<double, size_t, size_t>> pairs;  // (distance, sighting, candidate)
  for (size_t i = 0; i < seen.size(); ++i) {
    for (size_t k = 0; k < candidates_.size(); ++k) {
      const double d = (candidates_[k].p_W - seen[i].p_W).norm();
      if (d <= params_.association_m) pairs.emplace_back(d, i, k);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  constexpr size_t kNone = std::numeric_limits<size_t>::max();
  std::vector<size_t> match(seen.size(), kNone);
  std::vector<bool> sighted(candidates_.size(), false);
  for (const auto& [d, i, k] : pairs) {
    if (match[i] != kNone || sighted[k]) continue;
    match[i] = k;
    sighted[k] = true;
  }
  for (size_t i = 0; i < seen.size(); ++i) {
    if (match[i] == kNone) {
      match[i] = candidates_.size();
      candidates_.push_back({seen[i].p_W, params_.prior, 0, 0, false, std::nullopt});
      sighted.push_back(true);
    }
    Sighted(&candidates_[match[i]], seen[i].p_W, rates, at.t, events, out);
  }
  for (size_t k = 0; k < candidates_.size(); ++k) {
    if (sighted[k] || !planning::Contains(fp, candidates_[k].p_W)) continue;
    ++candidates_[k].looks;
    candidates_[k].posterior =
        planning::PosteriorAfterNoDetection(candidates_[k].posterior, rates.alpha, rates.beta);
  }
  candidates_.erase(
      std::remove_if(candidates_.begin(), candidates_.end(),
                     [](const Candidate& c) { return !c.reported && c.posterior < 1e-3; }),
      candidates_.end());
  Confirm(at, events, out);
}

bool DetectionDesk::Explained(const Candidate& c) const {
  // A report near c explains it unless another candidate of ours is nearer to that report:
  // one report accounts for one survivor, and two seen apart are two.
  for (const auto& [id, d] : detections_) {
    const Eigen::Vector2d p = d.p_W.head<2>();
    const double mine = (p - c.p_W).norm();
    if (mine > params_.association_m) continue;
    bool nearer_other = false;
    for (const auto& o : candidates_) {
      nearer_other = nearer_other || (&o != &c && (p - o.p_W).norm() < mine);
    }
    if (!nearer_other) return true;
  }
  return false;
}

void DetectionDesk::Confirm(const DeskContext& at, EventLog* events, Outbox* out) {
  for (auto& c : candidates_) {
    if (c.reported || c.posterior < params_.confirm_posterior ||
        c.sightings < params_.min_sightings) {
      continue;
    }
    if (at.live_owner && at.live_owner(c.p_W) != types::kNoAgent) {
      if (!c.deferred_p) c.deferred_p = at.p;
      if (Explained(c)) {
        c.reported = true;
        continue;
      }
      if (at.p - *c.deferred_p < params_.defer_to_owner_s) continue;
    }
    c.reported = true;
    // Someone reported this survivor already: one report per survivor.
    if (!Explained(c)) Report(c, at, events, out);
  }
}

void DetectionDesk::Report(const Candidate& c,
                           const DeskContext& at,
                           EventLog* events,
                           Outbox* out) {
  types::Detection d;
  d.detection_id = types::MakeDetectionId(self_, incarnation_, ++counter_);
  d.reporter_id = self_;
  d.mission_time_s = at.t;
  d.p_W = Eigen::Vector3d(c.p_W.x(), c.p_W.y(), terrain_.Height(c.p_W));
  d.confidence = c.posterior;
  d.looks = c.looks;
  detections_[d.detection_id] = d;
  out->detection.push_back(at.leader ? Relayed(d) : d);
  events
      ->Emit(out, at.t, types::Severity::kInfo, "detection",
             "agent " + std::to_string(self_) + " found a survivor at (" +
                 std::to_string(static_cast<int>(c.p_W.x())) + ", " +
                 std::to_string(static_cast<int>(c.p_W.y())) + ")")
      .p_W = d.p_W;
}

void DetectionDesk::Republish(bool all, bool leader, const Gone& gone, Outbox* out) const {
  for (const auto& [id, d] : detections_) {
    const bool acked = acked_.count(id) > 0;
    if (acked && !all) continue;
    if (leader || (!acked && d.reporter_id != self_ && gone(d.reporter_id))) {
      out->detection.push_back(Relayed(d));
    } else if (d.reporter_id == self_) {
      out->detection.push_back(d);
    }
  }
}

std::uint32_t DetectionDesk::Unacked(bool leader, const Gone& gone) const {
  std::uint32_t n = 0;
  for (const auto& [id, d] : detections_) {
    const bool mine = leader || d.reporter_id == self_ || gone(d.reporter_id);
    if (!acked_.count(id) && mine) ++n;
  }
  return n;
}

}  // namespace swarm::brain
