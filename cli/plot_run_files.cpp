#include "cli/plot_run_files.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "sim/input_error.hpp"

namespace herbert::cli {
namespace {

/// Fields of one CSV line (no quoting: neither file quotes anything).
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

/// The file's lines; throws InputError if it cannot be read or has no header.
std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot be read");
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  if (out.empty()) throw InputError(path, 0, "is empty: expected a header row");
  return out;
}

double number(const std::string& path, std::size_t line, const std::string& field) {
  double v = 0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (error != std::errc() || end != field.data() + field.size() || !std::isfinite(v))
    throw InputError(path, static_cast<int>(line), "'" + field + "' is not a finite number");
  return v;
}

}  // namespace

RunTrace readTrace(const std::string& path) {
  const std::vector<std::string> text = lines(path);
  const std::vector<std::string> header = split(text[0]);
  const auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end()) throw InputError(path, 1, "no column '" + name + "'");
    return static_cast<std::size_t>(at - header.begin());
  };
  RunTrace t;
  std::vector<std::pair<std::vector<double>*, std::size_t>> wanted = {
      {&t.time_s, column("time_s")},         {&t.base_x_m, column("base_x_m")}, {&t.base_y_m, column("base_y_m")},
      {&t.base_yaw_rad, column("base_yaw_rad")}, {&t.hand_x_m, column("hand_x_m")}, {&t.hand_y_m, column("hand_y_m")},
      {&t.hand_z_m, column("hand_z_m")}};
  // Every can column pair <can>.x_m, <can>.y_m.
  const std::string suffix = ".x_m";
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c].size() > suffix.size() && header[c].ends_with(suffix))
      t.cans.push_back({header[c].substr(0, header[c].size() - suffix.size()), {}, {}});
  for (RunTrace::CanPath& can : t.cans)
    wanted.insert(wanted.end(), {{&can.x_m, column(can.name + ".x_m")}, {&can.y_m, column(can.name + ".y_m")}});
  for (std::size_t i = 1; i < text.size(); ++i) {
    const std::vector<std::string> fields = split(text[i]);
    if (fields.size() != header.size())
      throw InputError(path, static_cast<int>(i + 1), std::to_string(fields.size()) + " fields where the header has " +
                                                          std::to_string(header.size()));
    for (const auto& [values, c] : wanted) values->push_back(number(path, i + 1, fields[c]));
  }
  if (t.time_s.empty()) throw InputError(path, 0, "has no rows: the trial recorded nothing");
  return t;
}

ControlTimeline readControl(const std::string& path) {
  const std::vector<std::string> text = lines(path);
  const std::vector<std::string> header = split(text[0]);
  if (header.size() < 2 || header.front() != "time_s" || header.back() != "active")
    throw InputError(path, 1, "expected the header time_s,<wire>...,active");
  ControlTimeline c;
  c.wires.assign(header.begin() + 1, header.end() - 1);
  for (std::size_t i = 1; i < text.size(); ++i) {
    const std::vector<std::string> fields = split(text[i]);
    if (fields.size() != header.size())
      throw InputError(path, static_cast<int>(i + 1), std::to_string(fields.size()) + " fields where the header has " +
                                                          std::to_string(header.size()));
    ControlTimeline::Row row;
    row.time_s = number(path, i + 1, fields[0]);
    row.module.assign(fields.begin() + 1, fields.end() - 1);
    c.rows.push_back(std::move(row));
  }
  return c;
}

}  // namespace herbert::cli
