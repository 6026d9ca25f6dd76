#include "sim/trace_csv.hpp"

#include <charconv>
#include <stdexcept>
#include <system_error>

namespace herbert {
namespace {

/// RFC 4180 quoting, needed only if a URDF or world name holds a comma, quote or line break.
void appendField(std::string& row, const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) {
    row += text;
    return;
  }
  row += '"';
  for (char c : text) {
    if (c == '"') row += '"';
    row += c;
  }
  row += '"';
}

/// Shortest decimal form that parses back to exactly `v` (std::to_chars' round-trip guarantee).
void appendNumber(std::string& row, double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  if (ec != std::errc()) throw std::logic_error("cannot format a number for the trace");
  row.append(buffer, end);
}

}  // namespace

CsvTraceSink::CsvTraceSink(const std::string& path) : file_(path) {}

void CsvTraceSink::begin(const TraceHeader& header) {
  if (begun_) throw std::logic_error("trace header given twice");
  begun_ = true;
  joint_count_ = header.joint_names.size();
  can_count_ = header.can_names.size();
  row_ = "time_s,base_x_m,base_y_m,base_yaw_rad";
  for (const auto& joint : header.joint_names) {
    row_ += ',';
    appendField(row_, joint);
  }
  row_ += ",hand_x_m,hand_y_m,hand_z_m,hand_pitch_rad";
  for (const auto& can : header.can_names)
    for (const char* column : {".x_m", ".y_m", ".z_m", ".tilt_rad"}) {
      row_ += ',';
      appendField(row_, can + column);
    }
  row_ += '\n';
  file_.stream() << row_;
}

void CsvTraceSink::frame(const TraceFrame& frame) {
  if (!begun_) throw std::logic_error("trace frame before the header");
  if (frame.joint_positions.size() != joint_count_ || frame.cans.size() != 4 * can_count_)
    throw std::logic_error("trace frame does not match the header's joints and cans");
  row_.clear();
  appendNumber(row_, frame.time_s);
  for (double v : {frame.base_x_m, frame.base_y_m, frame.base_yaw_rad}) {
    row_ += ',';
    appendNumber(row_, v);
  }
  for (double v : frame.joint_positions) {
    row_ += ',';
    appendNumber(row_, v);
  }
  for (double v : {frame.hand_x_m, frame.hand_y_m, frame.hand_z_m, frame.hand_pitch_rad}) {
    row_ += ',';
    appendNumber(row_, v);
  }
  for (double v : frame.cans) {
    row_ += ',';
    appendNumber(row_, v);
  }
  row_ += '\n';
  file_.stream() << row_;
}

void CsvTraceSink::close() {
  if (!begun_) throw std::logic_error("trace closed before its header was given");
  file_.commit();
}

}  // namespace herbert
