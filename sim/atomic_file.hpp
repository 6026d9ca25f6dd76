#pragma once
// A results file that is either complete or absent: it is written under a temporary name beside
// its destination and renamed into place only when the writer says it is done. A writer that
// fails or throws part-way leaves nothing behind (design.md: "never half-writes results").

#include <fstream>
#include <string>

namespace herbert {

class AtomicFile {
 public:
  /// Opens `<path>.partial` for writing; throws std::runtime_error if it cannot.
  explicit AtomicFile(std::string path);
  /// Removes the temporary file unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  /// Flushes, checks every write succeeded, and renames the file into place; throws
  /// std::runtime_error (and removes the temporary) if any of that fails.
  void commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace herbert
