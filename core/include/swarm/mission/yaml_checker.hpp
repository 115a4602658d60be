// Reading a YAML file a user wrote: values converted and checked field by field, every problem
// recorded as "file:line: field: reason (got value)" instead of stopping at the first, so a user
// fixes a file in one pass. The scenario loader, the campaign files and the placement files
// all read through it.
#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace swarm::mission {

class YamlChecker {
 public:
  explicit YamlChecker(std::string source) : source_(std::move(source)) {}

  /// A problem at node `at` (its line; 0 when it is not in the file).
  void Problem(const YAML::Node& at,
               const std::string& field,
               const std::string& reason,
               const std::string& got = "");
  void Problem(int line,
               const std::string& field,
               const std::string& reason,
               const std::string& got = "");
  /// A problem at `at`, showing the value found there (a scalar, or a short flow of a list).
  void ProblemShowing(const YAML::Node& at, const std::string& field, const std::string& reason);

  /// The 1-based line of a node, 0 when it is not in the file.
  static int LineOf(const YAML::Node& n);
  /// What a node is, for a message: 'its text', a list, a mapping, nothing.
  static std::string Shown(const YAML::Node& n);
  static std::string Join(const std::string& path, const std::string& key);

  /// Reports keys of `map` not in `allowed`, and keys given twice. False if not a mapping.
  bool Keys(const YAML::Node& map, const std::string& path, const std::set<std::string>& allowed);
  /// Reads a number in [lo, hi]; a missing key keeps `*out` unless `required`. @returns whether
  /// a value was read.
  bool Number(const YAML::Node& map,
              const std::string& key,
              const std::string& path,
              double lo,
              double hi,
              double* out,
              bool required = false);
  bool Integer(const YAML::Node& map,
               const std::string& key,
               const std::string& path,
               long long lo,
               long long hi,
               long long* out,
               bool required = false);
  bool Text(const YAML::Node& map,
            const std::string& key,
            const std::string& path,
            std::string* out,
            bool required = false);
  void Bool(const YAML::Node& map, const std::string& key, const std::string& path, bool* out);
  /// Reads one of `choices` (text) into the mapped value.
  template <typename T>
  void Choice(const YAML::Node& map,
              const std::string& key,
              const std::string& path,
              const std::map<std::string, T>& choices,
              T* out,
              bool required = false) {
    std::string s;
    const std::size_t before = problems_.size();
    Text(map, key, path, &s, required);
    if (problems_.size() != before || s.empty()) return;
    const auto it = choices.find(s);
    if (it == choices.end()) {
      std::string known;
      for (const auto& c : choices) known += (known.empty() ? "" : ", ") + c.first;
      Problem(map[key], Join(path, key), "must be one of: " + known, "'" + s + "'");
      return;
    }
    *out = it->second;
  }
  /// Reads a list of `dim` numbers, e.g. [x, y] or [x, y, z].
  bool Vector(const YAML::Node& n, const std::string& field, int dim, Eigen::VectorXd* out);
  bool Point2(const YAML::Node& n, const std::string& field, Eigen::Vector2d* out);

  /// The problems found, the first kMaxProblems of them and a line saying how many more.
  std::vector<std::string> problems() const;
  bool clean() const { return problems_.empty(); }
  const std::string& source() const { return source_; }

  static bool ToDouble(const YAML::Node& n, double* out);
  static bool ToInteger(const std::string& s, long long* out);

 private:
  YAML::Node Present(const YAML::Node& map,
                     const std::string& key,
                     const std::string& path,
                     bool required);
  static constexpr std::size_t kMaxProblems = 50;
  std::size_t unlisted_ = 0;
  std::string source_;
  std::vector<std::string> problems_;
};

}  // namespace swarm::mission
