#pragma once
// A trial's recorded frames as a compact CSV (trace.csv): one header row of column names, then
// one row per recorder tick. Numbers are written in the shortest form that reads back to the
// same double, so two identical trials give byte-identical files. The file appears only when
// close() succeeds; a trial that throws leaves no trace.csv behind.
//
// Columns: time_s, base_x_m, base_y_m, base_yaw_rad, one per movable joint (named as in the
// URDF; rad or m), hand_x_m, hand_y_m, hand_z_m, hand_pitch_rad, then for each can
// <can>.x_m, <can>.y_m, <can>.z_m, <can>.tilt_rad.

#include <string>

#include "sim/atomic_file.hpp"
#include "sim/trial.hpp"

namespace herbert {

class CsvTraceSink final : public TraceSink {
 public:
  /// Starts writing (to a temporary beside `path`); throws std::runtime_error if it cannot.
  explicit CsvTraceSink(const std::string& path);

  void begin(const TraceHeader& header) override;
  /// Throws std::logic_error if the frame does not match the header's columns.
  void frame(const TraceFrame& frame) override;
  /// Puts the finished file in place; throws std::runtime_error if writing failed, and
  /// std::logic_error if begin() was never called.
  void close();

 private:
  AtomicFile file_;
  bool begun_ = false;
  std::size_t joint_count_ = 0;
  std::size_t can_count_ = 0;
  std::string row_;  ///< reused between frames
};

}  // namespace herbert
