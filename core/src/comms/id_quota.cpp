// How fast one writer may bring new ids onto a topic: see id_quota.hpp.
#include "swarm/comms/id_quota.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::comms {

bool IdQuotaParams::IsValid(std::string* error) const {
  if (!(burst >= 1.0 && std::isfinite(burst))) {
    if (error) *error = "burst must be at least 1";
    return false;
  }
  if (!(per_s > 0.0 && std::isfinite(per_s))) {
    if (error) *error = "per_s must be positive";
    return false;
  }
  return true;
}

NewIdQuota::NewIdQuota(IdQuotaParams params) : params_(params) {
  std::string error;
  if (!params_.IsValid(&error)) throw std::invalid_argument("id quota: " + error);
}

std::string NewIdQuota::Refusal() const {
  auto n = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  return "its writer brings new ids faster than the quota (" + n(params_.burst) +
         " at once, then " + n(params_.per_s) + " a second)";
}

bool NewIdQuota::Admit(const WriterKey& writer, std::uint64_t id, double now_s) {
  if (admitted_.count(id)) return true;
  const auto [it, fresh] = buckets_.emplace(writer, Bucket{params_.burst, now_s});
  Bucket& b = it->second;
  if (!fresh) {
    b.tokens = std::min(params_.burst, b.tokens + params_.per_s * std::max(0.0, now_s - b.at_s));
    b.at_s = now_s;
  }
  if (b.tokens < 1.0) {
    ++refused_;
    return false;
  }
  b.tokens -= 1.0;
  admitted_.insert(id);
  return true;
}

}  // namespace swarm::comms
