// A mutex-guarded queue that DDS listener threads fill and the process' loop drains.
#pragma once

#include <mutex>
#include <vector>

namespace swarm::app {

template <typename T>
class Inbox {
 public:
  void Push(T item) {
    std::lock_guard<std::mutex> lock(mutex_);
    items_.push_back(std::move(item));
  }
  /// Everything queued so far, oldest first; the inbox is left empty.
  std::vector<T> Drain() {
    std::vector<T> out;
    std::lock_guard<std::mutex> lock(mutex_);
    out.swap(items_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::vector<T> items_;
};

}  // namespace swarm::app
