#include "dancepro/io/error.hpp"

#include <utility>

namespace dancepro {
namespace {

std::string located(const std::string& file, long line, const std::string& message) {
  if (file.empty()) return message;
  if (line <= 0) return file + ": " + message;
  return file + ":" + std::to_string(line) + ": " + message;
}

}  // namespace

Error::Error(std::string message) : Error(std::string(), 0, std::move(message)) {}

Error::Error(std::string file, std::string message)
    : Error(std::move(file), 0, std::move(message)) {}

Error::Error(std::string file, long line, std::string message)
    : std::runtime_error(located(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

}  // namespace dancepro
