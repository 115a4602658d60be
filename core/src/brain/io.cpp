// The brain's outbox and the numbering of its events.
#include "swarm/brain/io.hpp"

#include <utility>

namespace swarm::brain {

void Outbox::Clear() {
  election.clear();
  allocation.clear();
  coverage.clear();
  detection.clear();
  rescue.clear();
  event.clear();
}

bool Outbox::Empty() const {
  return election.empty() && allocation.empty() && coverage.empty() && detection.empty() &&
         rescue.empty() && event.empty();
}

types::Event& EventLog::Emit(
    Outbox* out, double t, types::Severity sev, const std::string& code, const std::string& text) {
  types::Event e;
  e.source_id = self_;
  e.seq = ++seq_;
  e.mission_time_s = t;
  e.severity = sev;
  e.code = code;
  e.text = text;
  out->event.push_back(std::move(e));
  return out->event.back();
}

}  // namespace swarm::brain
