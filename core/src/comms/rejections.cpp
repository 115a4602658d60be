// Rate-limited reports of rejected samples: see rejections.hpp.
#include "swarm/comms/rejections.hpp"

namespace swarm::comms {

std::string RejectionSummary::Text() const {
  std::string text =
      "rejected " + std::to_string(count) + " " + topic + " sample" + (count == 1 ? "" : "s");
  if (total != count) text += " (" + std::to_string(total) + " in all)";
  return text + "; last: " + last_why;
}

void RejectionDigest::Note(const std::string& topic, const std::string& why) {
  Topic& t = topics_[topic];
  ++t.pending;
  ++t.total;
  ++total_;
  t.last_why = why;
}

std::vector<RejectionSummary> RejectionDigest::Due(double now_s) {
  std::vector<RejectionSummary> due;
  for (auto& [name, t] : topics_) {
    if (t.pending == 0 || (t.reported && now_s - t.reported_s < period_s_)) continue;
    due.push_back({name, t.pending, t.total, t.last_why});
    t.pending = 0;
    t.reported = true;
    t.reported_s = now_s;
  }
  return due;
}

}  // namespace swarm::comms
