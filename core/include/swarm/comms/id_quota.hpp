// How fast one writer may bring new ids onto a topic whose ids anyone can make up.
//
// Detections are keyed by their id in the application, not by DDS: a reader takes every
// report and deduplicates it by id. A writer that makes up ids as fast as it can (about a
// thousand a second on loopback) would otherwise fill the ground station with survivors nobody
// saw. So each writer (DDS GUID) has a bucket of new ids: `burst` at first, refilled at `per_s`
// a second; an id already admitted passes free (re-sends, relays of known reports). An honest
// searcher reports a survivor every few seconds at most, and a new leader relaying what it knows
// brings ids the reader already has. What the quota refuses is dropped and counted by the
// caller; the flood costs its writer, not the swarm.
// No clock inside: the caller passes its monotonic time.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>

#include "swarm/comms/silence_watch.hpp"

namespace swarm::comms {

struct IdQuotaParams {
  double burst = 64.0;  ///< new ids a writer may bring at once
  double per_s = 1.0;   ///< and then per second
  bool IsValid(std::string* error) const;
};

class NewIdQuota {
 public:
  /// @throws std::invalid_argument if params are invalid.
  explicit NewIdQuota(IdQuotaParams params = {});

  /// Whether `writer` may bring `id` at time now_s: true for an id admitted before (from any
  /// writer), or while the writer has a token left (then spent).
  bool Admit(const WriterKey& writer, std::uint64_t id, double now_s);
  /// Ids refused so far.
  std::uint64_t refused() const { return refused_; }
  /// Why an id was refused, for logs and rejection counts.
  std::string Refusal() const;

 private:
  struct Bucket {
    double tokens = 0.0;
    double at_s = 0.0;
  };
  IdQuotaParams params_;
  std::map<WriterKey, Bucket> buckets_;
  std::set<std::uint64_t> admitted_;
  std::uint64_t refused_ = 0;
};

}  // namespace swarm::comms
