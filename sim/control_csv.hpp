#pragma once
// The who-is-in-charge trace (control.csv, issue 5): a header `time_s,<drive wire>...,active`,
// then one row whenever the module driving a resource wire or the set of active modules changes
// (the state between rows is that of the row before). A wire column holds the module whose
// packet the resource acts on, empty when none does and the resource's default applies;
// `active` lists the modules whose gate is open, separated by spaces. Written atomically.

#include <string>

#include "sim/atomic_file.hpp"
#include "sim/trial.hpp"

namespace herbert {

class CsvControlSink final : public ControlSink {
 public:
  /// Starts writing (to a temporary beside `path`); throws std::runtime_error if it cannot.
  explicit CsvControlSink(const std::string& path);

  /// The first row fixes the columns; throws std::logic_error if a later row's wires differ.
  void row(const ControlRow& row) override;
  /// Puts the finished file in place (a header only, if no row came: a scripted trial).
  void close();

 private:
  AtomicFile file_;
  std::vector<std::string> wires_;
  bool header_written_ = false;
};

}  // namespace herbert
