// Reading a user's YAML, every problem recorded with its line: see yaml_checker.hpp.
#include "swarm/mission/yaml_checker.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace swarm::mission {

void YamlChecker::Problem(const YAML::Node& at,
                          const std::string& field,
                          const std::string& reason,
                          const std::string& got) {
  Problem(LineOf(at), field, reason, got);
}

void YamlChecker::Problem(int line,
                          const std::string& field,
                          const std::string& reason,
                          const std::string& got) {
  // A file with thousands of faults gets the first ones and a count, not a wall of lines.
  if (problems_.size() >= kMaxProblems) {
    ++unlisted_;
    return;
  }
  std::ostringstream os;
  os << source_ << ":" << line << ": " << field << ": " << reason;
  if (!got.empty()) os << " (got " << got << ")";
  problems_.push_back(os.str());
}

void YamlChecker::ProblemShowing(const YAML::Node& at,
                                 const std::string& field,
                                 const std::string& reason) {
  std::string got;
  if (at.IsDefined() && at.IsScalar()) {
    got = "'" + at.Scalar() + "'";
  } else if (at.IsDefined() && at.IsSequence()) {
    YAML::Emitter e;
    e << YAML::Flow << at;
    got = e.good() ? e.c_str() : "a list";
    if (got.size() > 60) got = got.substr(0, 57) + "...";
  }
  Problem(at, field, reason, got);
}

int YamlChecker::LineOf(const YAML::Node& n) {
  if (!n.IsDefined()) return 0;
  const int line = n.Mark().line;
  return line < 0 ? 0 : line + 1;
}

std::string YamlChecker::Shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  if (n.IsNull()) return "nothing";
  return "?";
}

std::string YamlChecker::Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

bool YamlChecker::Keys(const YAML::Node& map,
                       const std::string& path,
                       const std::set<std::string>& allowed) {
  if (!map.IsMap()) {
    Problem(map, path, "must be a mapping", Shown(map));
    return false;
  }
  std::map<std::string, int> seen;  // yaml-cpp keeps a repeated key's first value, silently
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    const auto [first, fresh] = seen.emplace(key, LineOf(kv.first));
    if (!fresh) {
      Problem(kv.first, Join(path, key),
              "is given twice (first at line " + std::to_string(first->second) + ")",
              "'" + key + "'");
    }
    if (allowed.count(key) == 0) {
      std::string known;
      for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
      Problem(kv.first, Join(path, key), "unknown key; expected one of: " + known, "'" + key + "'");
    }
  }
  return true;
}

// The value of `key`, or an undefined node (a problem if it is `required`).
YAML::Node YamlChecker::Present(const YAML::Node& map,
                                const std::string& key,
                                const std::string& path,
                                bool required) {
  const YAML::Node n = map[key];
  if (!n.IsDefined() && required) Problem(map, Join(path, key), "is required");
  return n;
}

bool YamlChecker::Number(const YAML::Node& map,
                         const std::string& key,
                         const std::string& path,
                         double lo,
                         double hi,
                         double* out,
                         bool required) {
  const YAML::Node n = Present(map, key, path, required);
  if (!n.IsDefined()) return false;
  const std::string field = Join(path, key);
  double v = 0.0;
  if (!ToDouble(n, &v)) {
    Problem(n, field, "must be a number", Shown(n));
    return false;
  }
  if (!(v >= lo && v <= hi)) {
    std::ostringstream r;
    r << std::setprecision(15) << "must be in [" << lo << ", " << hi << "]";
    Problem(n, field, r.str(), n.Scalar());
    return false;
  }
  *out = v;
  return true;
}

bool YamlChecker::Integer(const YAML::Node& map,
                          const std::string& key,
                          const std::string& path,
                          long long lo,
                          long long hi,
                          long long* out,
                          bool required) {
  const YAML::Node n = Present(map, key, path, required);
  if (!n.IsDefined()) return false;
  const std::string field = Join(path, key);
  long long v = 0;
  if (!n.IsScalar() || !ToInteger(n.Scalar(), &v)) {
    Problem(n, field, "must be a whole number", Shown(n));
    return false;
  }
  if (v < lo || v > hi) {
    Problem(n, field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
            n.Scalar());
    return false;
  }
  *out = v;
  return true;
}

bool YamlChecker::Text(const YAML::Node& map,
                       const std::string& key,
                       const std::string& path,
                       std::string* out,
                       bool required) {
  const YAML::Node n = Present(map, key, path, required);
  if (!n.IsDefined()) return false;
  const std::string field = Join(path, key);
  if (!n.IsScalar()) {
    Problem(n, field, "must be text", Shown(n));
    return false;
  }
  *out = n.Scalar();
  return true;
}

void YamlChecker::Bool(const YAML::Node& map,
                       const std::string& key,
                       const std::string& path,
                       bool* out) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return;
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "true") {
    *out = true;
  } else if (s == "false") {
    *out = false;
  } else {
    Problem(n, Join(path, key), "must be true or false", Shown(n));
  }
}

bool YamlChecker::Vector(const YAML::Node& n,
                         const std::string& field,
                         int dim,
                         Eigen::VectorXd* out) {
  if (!n.IsSequence() || static_cast<int>(n.size()) != dim) {
    Problem(n, field, "must be a list of " + std::to_string(dim) + " numbers", Shown(n));
    return false;
  }
  out->resize(dim);
  for (int i = 0; i < dim; ++i) {
    double v = 0.0;
    if (!ToDouble(n[i], &v)) {
      Problem(n[i], field + "[" + std::to_string(i) + "]", "must be a number", Shown(n[i]));
      return false;
    }
    (*out)(i) = v;
  }
  return true;
}

bool YamlChecker::Point2(const YAML::Node& n, const std::string& field, Eigen::Vector2d* out) {
  Eigen::VectorXd v;
  if (!Vector(n, field, 2, &v)) return false;
  *out = v;
  return true;
}

std::vector<std::string> YamlChecker::problems() const {
  std::vector<std::string> out = problems_;
  if (unlisted_ > 0) {
    out.push_back(source_ + ": ... and " + std::to_string(unlisted_) + " more problem(s)");
  }
  return out;
}

bool YamlChecker::ToDouble(const YAML::Node& n, double* out) {
  if (!n.IsScalar()) return false;
  const std::string& s = n.Scalar();
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool YamlChecker::ToInteger(const std::string& s, long long* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end == s.c_str() || *end != '\0' || errno != 0) return false;
  *out = v;
  return true;
}

}  // namespace swarm::mission
