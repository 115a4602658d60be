// Each writer's silence on a periodic topic: the deadlines it missed, and when it has been
// silent long enough to count as lost. This is what the DDS deadline and MANUAL_BY_TOPIC
// liveliness QoS report, computed from arrival times instead of middleware timers. Fast DDS
// restarts a deadline timer and a liveliness timer on its event thread for every sample
// received and written, and wakes that thread to do it: at 25 agents that was 1400 futex calls
// and 750 context switches a second per agent, a third of its CPU. Pure: the caller gives the
// time, on one clock.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace swarm::comms {

/// Identifies the DataWriter a sample came from (its GUID), within this process' view.
using WriterKey = std::array<std::uint8_t, 16>;

class SilenceWatch {
 public:
  /// deadline_s: the longest expected gap between two samples of a writer; lease_s: the
  /// silence after which it is lost. Both positive.
  SilenceWatch(double deadline_s, double lease_s) : deadline_s_(deadline_s), lease_s_(lease_s) {}

  /// A sample of `writer` arrived at now_s. A writer heard again after it was reported lost
  /// is watched afresh.
  void Heard(const WriterKey& writer, double now_s);

  /// The writers silent for lease_s or more at now_s, each reported once per silence and then
  /// forgotten. Counts the deadlines that passed without a sample, one per deadline period,
  /// as a DDS reader would; a lost writer's deadlines stop counting.
  std::vector<WriterKey> Lost(double now_s);

  std::uint64_t deadlines_missed() const { return deadlines_missed_; }
  /// Writers heard and not yet reported lost.
  std::size_t watched() const { return writers_.size(); }

 private:
  struct Writer {
    double last_heard_s = 0.0;
    double next_deadline_s = 0.0;
  };
  // Counts the deadlines of w that passed by now_s.
  void CountDeadlines(Writer* w, double now_s);

  double deadline_s_;
  double lease_s_;
  std::map<WriterKey, Writer> writers_;
  std::uint64_t deadlines_missed_ = 0;
};

}  // namespace swarm::comms
