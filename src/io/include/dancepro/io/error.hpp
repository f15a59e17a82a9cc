// dancepro::Error — the one exception type for bad input and failed I/O.
//
// It carries where the problem is (a file, and a 1-based line where one is known) apart from the
// message, so that a tool can print the single line `error: FILE:LINE: message` and exit 2, and
// a library caller can inspect the parts. Programming errors (broken invariants) are not Errors.
#pragma once

#include <stdexcept>
#include <string>

namespace dancepro {

class Error : public std::runtime_error {
 public:
  explicit Error(std::string message);
  Error(std::string file, std::string message);
  Error(std::string file, long line, std::string message);

  // The file the error is about; empty when it is about no file (e.g. a bad argument).
  const std::string& file() const noexcept { return file_; }
  // 1-based line in file(), or 0 when the error is about the file as a whole.
  long line() const noexcept { return line_; }
  // The message without the location.
  const std::string& message() const noexcept { return message_; }

 private:
  std::string file_;
  long line_ = 0;
  std::string message_;
};

}  // namespace dancepro
