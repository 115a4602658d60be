// Figures over many runs, and the default verdict directory.
#include "stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "swarm/app/process.hpp"

namespace swarm::faults {

using nlohmann::json;

json Stats(std::vector<double> v, double scale) {
  if (v.empty()) return {{"n", 0}};
  std::sort(v.begin(), v.end());
  auto q = [&](double p) {
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
    return scale * v[std::min(v.size() - 1, k)];
  };
  double sum = 0.0;
  for (double x : v) sum += x;
  return {{"n", v.size()},
          {"mean", scale * sum / static_cast<double>(v.size())},
          {"p50", q(0.50)},
          {"p99", q(0.99)},
          {"max", scale * v.back()}};
}

std::string StatsLine(const json& s, const char* unit) {
  if (s["n"].get<std::size_t>() == 0) return "none measured";
  char buf[160];
  std::snprintf(buf, sizeof(buf), "p50 %.3f  p99 %.3f  max %.3f %s  (n = %zu)",
                s["p50"].get<double>(), s["p99"].get<double>(), s["max"].get<double>(), unit,
                s["n"].get<std::size_t>());
  return buf;
}

std::string DefaultOut(const std::string& name) { return app::DefaultRunDir(name, "runs/faults"); }

}  // namespace swarm::faults
