#include "dancepro/io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace dancepro::io {
namespace {
constexpr auto kTerminalInterval = std::chrono::milliseconds(100);
constexpr auto kPlainInterval = std::chrono::seconds(5);
constexpr int kBarWidth = 30;
}  // namespace

std::string format_duration(double seconds) {
  char text[32];
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds < 60) std::snprintf(text, sizeof text, "%.1fs", seconds);
  else if (seconds < 3600)
    std::snprintf(text, sizeof text, "%dm%02ds", static_cast<int>(seconds) / 60,
                  static_cast<int>(seconds) % 60);
  else
    std::snprintf(text, sizeof text, "%dh%02dm", static_cast<int>(seconds) / 3600,
                  static_cast<int>(seconds) / 60 % 60);
  return text;
}

bool Progress::is_terminal(std::FILE* out) { return ::isatty(::fileno(out)) == 1; }

Progress::Progress(std::string label, std::int64_t total, std::string unit, std::FILE* out)
    : label_(std::move(label)), unit_(std::move(unit)), total_(std::max<std::int64_t>(total, 0)),
      out_(out), terminal_(is_terminal(out)), start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  if (!finished_) finish();
}

void Progress::advance(std::int64_t n) { set(done_ + n); }

void Progress::set(std::int64_t done) {
  done_ = std::min(done, total_);
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ >= (terminal_ ? kTerminalInterval : kPlainInterval)) {
    last_draw_ = now;
    draw(false);
  }
}

void Progress::set_status(std::string status) { status_ = std::move(status); }

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  draw(true);
}

void Progress::draw(bool final) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = total_ > 0 ? static_cast<double>(done_) / total_ : 1.0;
  const double rate = elapsed > 0 ? done_ / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done_) / rate : NAN;
  const std::string timing = final ? "in " + format_duration(elapsed)
                                   : "ETA " + format_duration(eta);
  if (terminal_) {
    const int filled = static_cast<int>(fraction * kBarWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kBarWidth, '.');
    std::fprintf(out_, "\r%s [%s] %lld/%lld %s, %.1f %s/s, %s%s%s\033[K%s", label_.c_str(),
                 bar.c_str(), static_cast<long long>(done_), static_cast<long long>(total_),
                 unit_.c_str(), rate, unit_.c_str(), timing.c_str(), status_.empty() ? "" : ", ",
                 status_.c_str(), final ? "\n" : "");
  } else {
    std::fprintf(out_, "%s: %lld/%lld %s (%.0f%%), %.1f %s/s, %s%s%s\n", label_.c_str(),
                 static_cast<long long>(done_), static_cast<long long>(total_), unit_.c_str(),
                 100.0 * fraction, rate, unit_.c_str(), timing.c_str(),
                 status_.empty() ? "" : ", ", status_.c_str());
  }
  std::fflush(out_);
}

}  // namespace dancepro::io
