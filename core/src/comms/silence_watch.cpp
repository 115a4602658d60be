#include "swarm/comms/silence_watch.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::comms {

void SilenceWatch::CountDeadlines(Writer* w, double now_s) {
  if (now_s < w->next_deadline_s) return;
  // Each whole deadline period that passed without a sample is one miss.
  const double periods = std::floor((now_s - w->next_deadline_s) / deadline_s_) + 1.0;
  deadlines_missed_ += static_cast<std::uint64_t>(periods);
  w->next_deadline_s += periods * deadline_s_;
}

void SilenceWatch::Heard(const WriterKey& writer, double now_s) {
  auto [it, fresh] = writers_.try_emplace(writer);
  Writer& w = it->second;
  if (!fresh) CountDeadlines(&w, now_s);
  w.last_heard_s = now_s;
  w.next_deadline_s = now_s + deadline_s_;
}

std::vector<WriterKey> SilenceWatch::Lost(double now_s) {
  std::vector<WriterKey> lost;
  for (auto it = writers_.begin(); it != writers_.end();) {
    Writer& w = it->second;
    // Deadlines count up to the moment the writer is lost, not after.
    CountDeadlines(&w, std::min(now_s, w.last_heard_s + lease_s_));
    if (now_s - w.last_heard_s >= lease_s_) {
      lost.push_back(it->first);
      it = writers_.erase(it);
    } else {
      ++it;
    }
  }
  return lost;
}

}  // namespace swarm::comms
