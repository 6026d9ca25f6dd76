#include "sim/control_csv.hpp"

#include <charconv>
#include <stdexcept>

namespace herbert {

CsvControlSink::CsvControlSink(const std::string& path) : file_(path) {}

void CsvControlSink::row(const ControlRow& row) {
  std::ostream& out = file_.stream();
  if (!header_written_) {
    out << "time_s";
    for (const auto& w : row.in_charge) {
      out << ',' << w.wire;
      wires_.push_back(w.wire);
    }
    out << ",active\n";
    header_written_ = true;
  }
  if (row.in_charge.size() != wires_.size()) throw std::logic_error("control row with another set of wires");
  char time[32];
  const auto end = std::to_chars(time, time + sizeof time, row.time_s).ptr;
  out.write(time, end - time);
  for (std::size_t i = 0; i < row.in_charge.size(); ++i) {
    if (row.in_charge[i].wire != wires_[i]) throw std::logic_error("control row with another set of wires");
    out << ',' << row.in_charge[i].module;
  }
  out << ',';
  for (std::size_t i = 0; i < row.active.size(); ++i) out << (i ? " " : "") << row.active[i];
  out << '\n';
}

void CsvControlSink::close() {
  if (!header_written_) file_.stream() << "time_s,active\n";
  file_.commit();
}

}  // namespace herbert
