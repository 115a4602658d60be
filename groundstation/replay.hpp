// Run logs (gs_log.jsonl) read back: each record fed into the console model as it was heard,
// for the headless replay (all at once) and the console's (at a chosen speed).
#pragma once

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "console_model.hpp"

namespace swarm::gs {

/// Reads a run log line by line; a torn or foreign line is counted and skipped.
class RunLogReader {
 public:
  /// @returns false with *error naming the file when it cannot be read.
  bool Open(const std::string& path, std::string* error);
  /// The next record (an object with a numeric t_s); false at the end.
  bool Next(nlohmann::json* record);
  std::size_t lines() const { return lines_; }
  std::size_t unreadable() const { return unreadable_; }

 private:
  std::ifstream in_;
  std::size_t lines_ = 0;
  std::size_t unreadable_ = 0;
};

/// Feeds one run-log record into the model at console time record["t_s"]: samples, rejected
/// samples, lost writers and the commands the console sent. Membership is the model's own, from
/// the samples' timing, as it was live. @returns false for a record it cannot use (a malformed
/// sample is also counted by the model as rejected).
bool FeedRecord(const nlohmann::json& record, ConsoleModel* model);

}  // namespace swarm::gs
