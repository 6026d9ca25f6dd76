// CsvTraceSink: the header names every column, numbers read back bit for bit, and the file is
// either complete or absent.

#include "sim/trace_csv.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <numbers>
#include <sstream>

#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

using test_support::readFile;
using test_support::ScratchDir;

TraceHeader header() { return {{"shoulder", "elbow"}, {"can_1"}}; }

TraceFrame frame(double t) {
  TraceFrame f;
  f.time_s = t;
  f.base_x_m = 0.1;
  f.base_y_m = -1.0 / 3.0;
  f.base_yaw_rad = std::numbers::pi;
  f.joint_positions = {1e-300, -0.0};
  f.hand_x_m = 0.5;
  f.hand_y_m = 0.25;
  f.hand_z_m = 0.7;
  f.hand_pitch_rad = 0.01;
  f.cans = {1.0, 2.0, 0.061, 1.5707963267948966};
  return f;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

TEST(CsvTraceSink, HeaderNamesEveryColumnAndRowsRoundTrip) {
  ScratchDir dir;
  const auto path = dir / "trace.csv";
  CsvTraceSink sink(path.string());
  sink.begin(header());
  sink.frame(frame(0.0));
  sink.frame(frame(0.05));
  sink.close();

  std::istringstream in(readFile(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "time_s,base_x_m,base_y_m,base_yaw_rad,shoulder,elbow,hand_x_m,hand_y_m,hand_z_m,hand_pitch_rad,"
            "can_1.x_m,can_1.y_m,can_1.z_m,can_1.tilt_rad");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(split(line));
  ASSERT_EQ(rows.size(), 2u);
  const TraceFrame expected = frame(0.05);
  const std::vector<double> values = {expected.time_s,   expected.base_x_m,  expected.base_y_m,
                                      expected.base_yaw_rad, 1e-300,          -0.0,
                                      expected.hand_x_m, expected.hand_y_m,  expected.hand_z_m,
                                      expected.hand_pitch_rad, 1.0,           2.0,
                                      0.061,             1.5707963267948966};
  ASSERT_EQ(rows[1].size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double read = std::strtod(rows[1][i].c_str(), nullptr);
    EXPECT_EQ(std::memcmp(&read, &values[i], sizeof read), 0) << "column " << i << ": " << rows[1][i];
  }
  EXPECT_EQ(rows[1][1], "0.1");  // shortest form, not 0.10000000000000001
}

TEST(CsvTraceSink, FileAppearsOnlyOnClose) {
  ScratchDir dir;
  const auto path = dir / "trace.csv";
  {
    CsvTraceSink sink(path.string());
    sink.begin(header());
    sink.frame(frame(0.0));
    EXPECT_FALSE(std::filesystem::exists(path));
    sink.close();
  }
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);  // no temporary left
}

TEST(CsvTraceSink, AbandonedTraceLeavesNothing) {
  ScratchDir dir;
  {
    CsvTraceSink sink((dir / "trace.csv").string());
    sink.begin(header());
    sink.frame(frame(0.0));
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(CsvTraceSink, FrameMustMatchTheHeader) {
  ScratchDir dir;
  CsvTraceSink sink((dir / "trace.csv").string());
  EXPECT_THROW(sink.frame(frame(0.0)), std::logic_error);  // before the header
  sink.begin(header());
  TraceFrame short_frame = frame(0.0);
  short_frame.joint_positions.pop_back();
  EXPECT_THROW(sink.frame(short_frame), std::logic_error);
  TraceFrame odd_cans = frame(0.0);
  odd_cans.cans.push_back(0.0);
  EXPECT_THROW(sink.frame(odd_cans), std::logic_error);
}

TEST(CsvTraceSink, NamesWithCommasAreQuoted) {
  ScratchDir dir;
  const auto path = dir / "trace.csv";
  CsvTraceSink sink(path.string());
  sink.begin({{"a,b"}, {"say \"hi\""}});
  sink.close();
  EXPECT_EQ(readFile(path),
            "time_s,base_x_m,base_y_m,base_yaw_rad,\"a,b\",hand_x_m,hand_y_m,hand_z_m,hand_pitch_rad,"
            "\"say \"\"hi\"\".x_m\",\"say \"\"hi\"\".y_m\",\"say \"\"hi\"\".z_m\",\"say \"\"hi\"\".tilt_rad\"\n");
}

TEST(CsvTraceSink, UnwritableDirectoryThrows) {
  EXPECT_THROW(CsvTraceSink("/nonexistent-dir/trace.csv"), std::runtime_error);
}

}  // namespace
}  // namespace herbert
