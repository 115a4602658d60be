// Rejected samples, reported without flooding: a process that rejects what it hears says so
// on swarm/event, at once for the first rejection on a topic and then at most once a period
// with the count since. A hostile writer sending thousands of bad samples a second costs one
// event per topic per period. Pure: the caller gives the time.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace swarm::comms {

struct RejectionSummary {
  std::string topic;
  std::uint64_t count = 0;  ///< rejections on this topic since its last summary
  std::uint64_t total = 0;  ///< rejections on this topic since start
  std::string last_why;
  /// One line for an operator: "rejected 3 swarm/state samples (12 in all); last: ...".
  std::string Text() const;
};

class RejectionDigest {
 public:
  explicit RejectionDigest(double period_s = 5.0) : period_s_(period_s) {}

  void Note(const std::string& topic, const std::string& why);
  /// The summaries due at now_s (any clock, as long as it is one clock); each topic's count
  /// starts again from zero.
  std::vector<RejectionSummary> Due(double now_s);
  std::uint64_t total() const { return total_; }

 private:
  struct Topic {
    std::uint64_t pending = 0;
    std::uint64_t total = 0;
    std::string last_why;
    bool reported = false;
    double reported_s = 0.0;
  };
  double period_s_;
  std::map<std::string, Topic> topics_;
  std::uint64_t total_ = 0;
};

}  // namespace swarm::comms
