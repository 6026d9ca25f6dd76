#include "sim/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace herbert {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temp_path_(path_ + ".partial") {
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write '" + temp_path_ + "': " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;  // nothing useful to do if the temporary is already gone
  std::filesystem::remove(temp_path_, ignored);
}

void AtomicFile::commit() {
  out_.close();
  if (out_.fail()) throw std::runtime_error("writing '" + temp_path_ + "' failed");
  std::error_code ec;
  std::filesystem::rename(temp_path_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename '" + temp_path_ + "' to '" + path_ + "': " + ec.message());
  committed_ = true;
}

}  // namespace herbert
