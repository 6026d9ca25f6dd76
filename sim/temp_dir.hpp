#pragma once
// A private temporary directory, removed with everything in it when the object goes: for files
// a library insists on reading from disk (MuJoCo's XML) or a child process writes (a benchmark's
// batches).

#include <filesystem>
#include <string>

namespace herbert {

class TempDir {
 public:
  /// Makes $TMPDIR/<prefix>-XXXXXX; throws std::runtime_error if it cannot.
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace herbert
