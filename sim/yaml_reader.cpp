#include "sim/yaml_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace herbert::yaml {
namespace {

std::string describe(const Range& r) {
  std::ostringstream out;
  out << "a finite number";
  if (r.min == std::numeric_limits<double>::min()) out << " greater than 0";
  else if (r.min > -std::numeric_limits<double>::max()) out << " >= " << r.min;
  if (r.max < std::numeric_limits<double>::max()) out << (r.min > -std::numeric_limits<double>::max() ? " and" : "") << " <= " << r.max;
  return out.str();
}

}  // namespace

double Value::number(Range range) const {
  if (!node_.IsScalar()) fail("expected " + describe(range));
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected " + describe(range) + ", got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v) || v < range.min || v > range.max)
    fail("expected " + describe(range) + ", got '" + node_.Scalar() + "'");
  return v;
}

std::int64_t Value::integer(std::int64_t min, std::int64_t max) const {
  const std::string what = "expected a whole number from " + std::to_string(min) + " to " + std::to_string(max);
  if (!node_.IsScalar()) fail(what);
  std::int64_t v = 0;
  try {
    v = node_.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    fail(what + ", got '" + node_.Scalar() + "'");
  }
  if (v < min || v > max) fail(what + ", got '" + node_.Scalar() + "'");
  return v;
}

std::uint64_t Value::unsignedInteger() const {
  const std::string what = "expected a whole number >= 0";
  if (!node_.IsScalar() || node_.Scalar().starts_with('-')) fail(what);
  try {
    return node_.as<std::uint64_t>();
  } catch (const YAML::Exception&) {
    fail(what + ", got '" + node_.Scalar() + "'");
  }
}

bool Value::boolean() const {
  if (!node_.IsScalar()) fail("expected true or false");
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("expected true or false, got '" + node_.Scalar() + "'");
  }
}

std::string Value::string() const {
  if (!node_.IsScalar() || node_.Scalar().empty()) fail("expected a non-empty string");
  return node_.Scalar();
}

std::string Value::oneOf(const std::vector<std::string>& words) const {
  std::string list;
  for (const auto& w : words) list += (list.empty() ? "" : ", ") + w;
  if (!node_.IsScalar()) fail("expected one of: " + list);
  for (const auto& w : words)
    if (node_.Scalar() == w) return w;
  fail("expected one of: " + list + "; got '" + node_.Scalar() + "'");
}

std::vector<Value> Value::sequence(std::size_t min_size, std::size_t max_size) const {
  std::string what = "expected a list";
  if (min_size == max_size) what += " of " + std::to_string(min_size) + " items";
  else if (min_size > 0) what += " of at least " + std::to_string(min_size) + " items";
  if (!node_.IsSequence() || node_.size() < min_size || node_.size() > max_size) fail(what);
  std::vector<Value> items;
  items.reserve(node_.size());
  for (const auto& n : node_) items.emplace_back(n, file_);
  return items;
}

std::string Value::existingPath() const {
  namespace fs = std::filesystem;
  const fs::path p(string());
  const fs::path full = p.is_absolute() ? p : fs::path(*file_).parent_path() / p;
  std::error_code ec;
  if (!fs::is_regular_file(full, ec)) fail("no such file: '" + full.string() + "'");
  return fs::weakly_canonical(full, ec).string();
}

Map::Map(const Value& value) : value_(value) {
  if (!value.isMap()) value.fail("expected a mapping of keys to values");
}

bool Map::has(const std::string& key) const { return static_cast<bool>(value_.node()[key]); }

std::optional<Value> Map::optional(const std::string& key) {
  asked_.insert(key);
  const YAML::Node n = value_.node()[key];
  if (!n) return std::nullopt;
  if (n.IsNull()) throw InputError(value_.file(), n.Mark().line + 1, "'" + key + "' has no value");
  return Value(n, value_.fileHandle());
}

Value Map::required(const std::string& key) {
  auto v = optional(key);
  if (!v) value_.fail("missing required key '" + key + "'");
  return *v;
}

void Map::finish() const {
  for (const auto& kv : value_.node()) {
    const std::string key = kv.first.Scalar();
    if (asked_.count(key)) continue;
    std::string allowed;
    for (const auto& k : asked_) allowed += (allowed.empty() ? "" : ", ") + k;
    throw InputError(value_.file(), kv.first.Mark().line + 1,
                     "unknown key '" + key + "' (expected one of: " + allowed + ")");
  }
}

namespace {

Value parse(std::istream& in, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw InputError(name, e.mark.line + 1, "malformed YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError(name, 0, "the file is empty");
  return Value(root, file);
}

}  // namespace

Value loadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the file");
  return parse(in, path);
}

Value loadString(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return parse(in, name);
}

}  // namespace herbert::yaml
