// The ground station's account of a mission.
#include "swarm/ledger/tracker.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::ledger {
namespace {

bool OnGround(types::Mode m) {
  return m == types::Mode::kIdle || m == types::Mode::kLanded || m == types::Mode::kStaticHold;
}

}  // namespace

MissionTracker::MissionTracker(const mission::Scenario& scenario, double association_m)
    : scenario_(scenario),
      association_m_(association_m),
      grid_(scenario.area_W, scenario.coverage_cell_m),
      bound_(grid_, physics::Terrain(scenario.terrain)) {}

void MissionTracker::OnState(const types::AgentState& s) {
  auto it = agents_.find(s.agent_id);
  if (it != agents_.end() && it->second.incarnation == s.incarnation && s.seq <= it->second.seq) {
    return;  // stale
  }
  agents_[s.agent_id] = s;
  Separation(s);
  const auto taken = bound_.Witness(s.agent_id, s.p_W, s.mission_time_s);
  if (!taken.empty()) {
    grid_.Merge(taken);
    CheckSearchComplete(s.mission_time_s);
  }
  if (s.term > term_ || (s.term == term_ && s.leader_id != types::kNoAgent)) {
    term_ = std::max(term_, s.term);
    if (s.leader_id != types::kNoAgent) leader_ = s.leader_id;
  }
  Update(s.mission_time_s);
}

void MissionTracker::Separation(const types::AgentState& s) {
  if (OnGround(s.mode) || s.mode == types::Mode::kFailed) return;
  for (const auto& [id, o] : agents_) {
    const double age = s.mission_time_s - o.mission_time_s;
    if (id == s.agent_id || gone_.count(id) || OnGround(o.mode) || o.mode == types::Mode::kFailed ||
        std::abs(age) > 1.0) {
      continue;
    }
    const double d = (s.p_W - (o.p_W + age * o.v_W)).norm();
    if (d < min_separation_m_) {
      min_separation_m_ = d;
      closest_a_ = std::min(id, s.agent_id);
      closest_b_ = std::max(id, s.agent_id);
      closest_s_ = s.mission_time_s;
    }
  }
}

void MissionTracker::OnCoverage(const types::CoverageState& c) {
  if (c.cols != static_cast<std::uint32_t>(grid_.cols()) ||
      c.rows != static_cast<std::uint32_t>(grid_.rows())) {
    return;
  }
  // Only cells some agent's camera could have seen count (see SweepBound): one forged sample
  // must not complete the search.
  types::CoverageState bounded = c;
  const bool vouched = c.agent_id == leader_ || SoleLiveSearcher(c.agent_id);
  implausible_claims_ += bound_.Bound(&bounded, grid_.bits(), vouched).dropped;
  grid_.MergeWindow(bounded.first_byte, bounded.swept_bits);
  CheckSearchComplete(c.mission_time_s);
  Update(c.mission_time_s);
}

void MissionTracker::CheckSearchComplete(double t) {
  if (search_complete_s_ || grid_.CoveredFraction() < 1.0 - 1e-12) return;
  // Complete when this tracker knew it: a claim's own time may be old, or forged.
  search_complete_s_ = std::max(t, last_time_s_);
  search_ended_s_.reset();  // a late sweep (a lost one's, heard again) finished it
}

bool MissionTracker::OnDetection(const types::Detection& d) {
  if (scenario_.comms.leader_relays && d.relay_id == types::kNoAgent) {
    ++unrelayed_;
    return false;
  }
  if (detections_.count(d.detection_id)) {
    ++duplicates_;
    return false;
  }
  detections_[d.detection_id] = d;
  Update(d.mission_time_s);
  return true;
}

void MissionTracker::OnRescue(const types::RescueTask& r) {
  auto it = tasks_.find(r.task_id);
  if (it != tasks_.end()) {
    const auto& o = it->second;
    // As the agents order them: term, then revision, then (two updates of one revision) time.
    const bool newer = r.term != o.term           ? r.term > o.term
                       : r.revision != o.revision ? r.revision > o.revision
                                                  : r.mission_time_s >= o.mission_time_s;
    // A delivered task stays delivered.
    if (!newer || o.status == types::RescueStatus::kDelivered) return;
  }
  tasks_[r.task_id] = r;
  Update(r.mission_time_s);
}

bool MissionTracker::SoleLiveSearcher(types::AgentId id) const {
  int alive = 0;
  bool it_is = false;
  for (const auto& [aid, s] : agents_) {
    if (s.role != types::Role::kSearch || gone_.count(aid) || s.mode == types::Mode::kFailed) {
      continue;
    }
    ++alive;
    it_is = it_is || aid == id;
  }
  return alive == 1 && it_is;
}

void MissionTracker::SetGone(types::AgentId id, bool gone) {
  if (gone) {
    gone_.insert(id);
  } else {
    gone_.erase(id);
  }
  Update(last_time_s_);
}

int MissionTracker::DistinctReports(bool rescued_only) const {
  // Reports by different agents this close are one survivor seen twice; one agent's reports
  // are distinct survivors (it tells them apart itself, having seen them apart).
  struct Kept {
    Eigen::Vector2d p;
    std::set<types::AgentId> reporters;
  };
  std::vector<Kept> kept;
  for (const auto& [id, d] : detections_) {
    if (rescued_only && !Rescued(id)) continue;
    const Eigen::Vector2d p = d.p_W.head<2>();
    Kept* same = nullptr;
    double best = association_m_;
    for (auto& k : kept) {
      const double m = (k.p - p).norm();
      if (m <= best && !k.reporters.count(d.reporter_id)) {
        best = m;
        same = &k;
      }
    }
    if (same) {
      same->reporters.insert(d.reporter_id);
    } else {
      kept.push_back({p, {d.reporter_id}});
    }
  }
  return static_cast<int>(kept.size());
}

int MissionTracker::SurvivorsReported() const { return DistinctReports(false); }

int MissionTracker::NamedSurvivor(const types::Detection& d) const {
  int best = -1;
  double best_m = association_m_;
  for (size_t i = 0; i < scenario_.survivors.size(); ++i) {
    const double m = (d.p_W.head<2>() - scenario_.survivors[i].p_W).norm();
    if (m <= best_m) {
      best = static_cast<int>(i);
      best_m = m;
    }
  }
  return best;
}

std::vector<SurvivorAccount> MissionTracker::Survivors() const {
  std::vector<SurvivorAccount> out;
  for (const auto& s : scenario_.survivors) out.push_back({s.id, s.p_W, {}, false, 0});
  std::vector<std::pair<const types::Detection*, int>> named;
  for (const auto& [id, d] : detections_) {
    const int i = NamedSurvivor(d);
    if (i < 0) continue;
    named.push_back({&d, i});
    auto& a = out[static_cast<size_t>(i)];
    if (!a.reported_s || d.mission_time_s < *a.reported_s) a.reported_s = d.mission_time_s;
    a.rescued = a.rescued || Rescued(id);
  }
  for (auto& a : out) {
    if (a.reported_s) continue;
    for (const auto& [d, i] : named) {
      if ((d->p_W.head<2>() - a.p_W).norm() <= association_m_) {
        a.covered_by = scenario_.survivors[static_cast<size_t>(i)].id;
      }
    }
  }
  return out;
}

int MissionTracker::TrueSurvivorsFound() const { return static_cast<int>(FindTimes().size()); }

std::vector<double> MissionTracker::FindTimes() const {
  std::vector<double> out;
  for (const auto& a : Survivors()) {
    if (a.reported_s) out.push_back(*a.reported_s);
  }
  std::sort(out.begin(), out.end());
  return out;
}

int MissionTracker::FalseReports() const {
  int n = 0;
  for (const auto& [id, d] : detections_) {
    bool real = false;
    for (const auto& s : scenario_.survivors) {
      real = real || (d.p_W.head<2>() - s.p_W).norm() <= association_m_;
    }
    if (!real) ++n;
  }
  return n;
}

bool MissionTracker::Rescued(std::uint64_t detection_id) const {
  const auto& d = detections_.at(detection_id);
  for (const auto& [id, t] : tasks_) {
    if (t.status != types::RescueStatus::kDelivered) continue;
    for (auto member : t.detection_ids) {
      if (member == detection_id) return true;
      const auto it = detections_.find(member);
      if (it != detections_.end() &&
          (it->second.p_W.head<2>() - d.p_W.head<2>()).norm() <= association_m_) {
        return true;
      }
    }
  }
  return false;
}

int MissionTracker::SurvivorsRescued() const { return DistinctReports(true); }

int MissionTracker::TrueSurvivorsRescued() const {
  const auto all = Survivors();
  return static_cast<int>(
      std::count_if(all.begin(), all.end(), [](const SurvivorAccount& a) { return a.rescued; }));
}

int MissionTracker::AgentsAlive() const {
  int n = 0;
  for (const auto& [id, s] : agents_) {
    if (!gone_.count(id) && s.mode != types::Mode::kFailed) ++n;
  }
  return n;
}

bool MissionTracker::MissionComplete() const {
  if (!search_complete_s_ && !search_ended_s_) return false;
  if (agents_.size() < scenario_.agents.size() &&
      agents_.size() + gone_.size() < scenario_.agents.size()) {
    return false;
  }
  for (const auto& [id, s] : agents_) {
    if (gone_.count(id)) continue;
    // A report still held unacknowledged is on its way: not over until it is here.
    if (s.unacked_reports > 0) return false;
    if (s.mode == types::Mode::kFailed) continue;
    if (!OnGround(s.mode)) return false;
  }
  // A search-only mission (no rescuers) ends with the report.
  const bool rescuers = std::any_of(scenario_.agents.begin(), scenario_.agents.end(),
                                    [](const auto& a) { return a.role == types::Role::kRescue; });
  if (!rescuers || NoRescuerLeft()) return true;
  for (const auto& [id, d] : detections_) {
    if (!Rescued(id)) return false;
  }
  return true;
}

void MissionTracker::OnEvent(const types::Event& e) {
  if (e.code == "fault_accepted") faulted_.insert(e.source_id);
  // Out of searchers, or out of time (a swarm whose packs are swapped flew on until then, and
  // the mission never ended): either way no one will sweep again once all are down.
  const bool timeout = e.code == "search_timeout";
  if ((e.code == "search_exhausted" || timeout) && !exhausted_said_) {
    exhausted_said_ = true;
    timeout_said_ = timeout;
    Update(e.mission_time_s);
  }
  if (e.code == "rescue_exhausted" && !rescue_exhausted_said_) {
    rescue_exhausted_said_ = true;
    Update(e.mission_time_s);
  }
}

bool MissionTracker::NoRescuerLeft() const {
  if (!rescue_exhausted_said_) return false;
  // What the event says is checked against what this tracker heard: every rescuer failed,
  // gone, or on the ground having handed a task back (spent or recalled).
  std::set<types::AgentId> stood_down;
  for (const auto& [id, task] : tasks_) {
    if (task.status == types::RescueStatus::kAborted) stood_down.insert(task.rescuer_id);
  }
  for (const auto& a : scenario_.agents) {
    if (a.role != types::Role::kRescue || gone_.count(a.id)) continue;
    const auto it = agents_.find(a.id);
    if (it == agents_.end()) return false;
    if (it->second.mode == types::Mode::kFailed) continue;
    if (!stood_down.count(a.id) || !OnGround(it->second.mode)) return false;
  }
  return true;
}

bool MissionTracker::NoSearcherLeft() const {
  if (!exhausted_said_ || grid_.CoveredFraction() <= 0.0) return false;
  for (const auto& a : scenario_.agents) {
    if (a.role != types::Role::kSearch || gone_.count(a.id)) continue;
    const auto it = agents_.find(a.id);
    if (it == agents_.end()) return false;
    if (it->second.mode != types::Mode::kLanded && it->second.mode != types::Mode::kFailed) {
      return false;
    }
  }
  return true;
}

void MissionTracker::Update(double t) {
  last_time_s_ = std::max(last_time_s_, t);
  if (!search_complete_s_ && !search_ended_s_ && NoSearcherLeft()) search_ended_s_ = last_time_s_;
  if (!rescue_ended_s_ && NoRescuerLeft()) rescue_ended_s_ = last_time_s_;
  if (!completed_s_ && MissionComplete()) completed_s_ = last_time_s_;
}

}  // namespace swarm::ledger
