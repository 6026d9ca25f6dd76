#pragma once
// The one error type for bad user input: a file, a line and what was expected.
// The CLI turns it into "file:line: message" on stderr and exit status 2.

#include <stdexcept>
#include <string>

namespace herbert {

class InputError : public std::runtime_error {
 public:
  /// line is 1-based; 0 when the problem belongs to the whole file (empty, unreadable).
  InputError(std::string file, int line, const std::string& message)
      : std::runtime_error(format(file, line, message)), file_(std::move(file)), line_(line) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& message) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + message : file + ": " + message;
  }
  std::string file_;
  int line_;
};

}  // namespace herbert
