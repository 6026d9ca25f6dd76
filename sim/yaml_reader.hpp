#pragma once
// Strict reading of YAML input files on top of yaml-cpp: every value is type- and range-checked,
// every mapping rejects keys nobody asked for, and every complaint names the file and line.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sim/input_error.hpp"

namespace herbert::yaml {

/// Closed range a number must lie in; NaN and infinities are always rejected.
struct Range {
  double min = -std::numeric_limits<double>::max();
  double max = std::numeric_limits<double>::max();
  static Range positive() { return {std::numeric_limits<double>::min(), std::numeric_limits<double>::max()}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::max()}; }
};

/// One YAML value, with the file it came from for error messages.
class Value {
 public:
  Value(YAML::Node node, std::shared_ptr<const std::string> file) : node_(std::move(node)), file_(std::move(file)) {}

  int line() const { return node_.Mark().line + 1; }
  const std::string& file() const { return *file_; }
  [[noreturn]] void fail(const std::string& message) const { throw InputError(*file_, line(), message); }

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }

  double number(Range range = {}) const;
  std::int64_t integer(std::int64_t min, std::int64_t max) const;
  std::uint64_t unsignedInteger() const;
  bool boolean() const;
  std::string string() const;  ///< non-empty scalar
  /// One of the listed words; the message names them all.
  std::string oneOf(const std::vector<std::string>& words) const;
  std::vector<Value> sequence(std::size_t min_size = 0, std::size_t max_size = SIZE_MAX) const;
  /// A sequence of exactly N numbers, each in range.
  template <int N>
  Eigen::Matrix<double, N, 1> vector(Range range = {}) const {
    auto items = sequence(N, N);
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = items[i].number(range);
    return v;
  }
  /// A path relative to the directory of this value's file, made absolute; must exist.
  std::string existingPath() const;

  const YAML::Node& node() const { return node_; }
  const std::shared_ptr<const std::string>& fileHandle() const { return file_; }

 private:
  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
};

/// A mapping whose keys are checked: ask for each key you know, then call finish().
class Map {
 public:
  explicit Map(const Value& value);  ///< fails unless value is a mapping

  Value required(const std::string& key);
  std::optional<Value> optional(const std::string& key);
  bool has(const std::string& key) const;
  /// Fails on the first key that was never asked for, naming the keys that are allowed.
  void finish() const;

  const Value& value() const { return value_; }
  [[noreturn]] void fail(const std::string& message) const { value_.fail(message); }

 private:
  Value value_;
  std::set<std::string> asked_;
};

/// Parses a whole file. An unreadable, empty or malformed file fails with its line.
Value loadFile(const std::string& path);
/// Parses text held in memory (tests); `name` stands for the file in messages.
Value loadString(const std::string& text, const std::string& name);

}  // namespace herbert::yaml
