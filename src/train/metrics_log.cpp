#include "dancepro/train/metrics_log.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::train {
namespace {

constexpr const char* kFixedHeader = "stage,epoch,step,seconds";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// Shortest text that reads back as the same double.
std::string format(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

double parse(const std::string& text, const std::filesystem::path& path, long line) {
  double v = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), v);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size())
    throw Error(path.string(), line, "not a number: '" + text + "'");
  return v;
}

}  // namespace

MetricsLog::MetricsLog(std::filesystem::path path) : path_(std::move(path)) {}

void MetricsLog::resume(std::int64_t up_to_epoch) {
  rows_.clear();
  columns_.clear();
  std::ifstream in(path_);
  if (!in) return;
  std::string line;
  if (!std::getline(in, line)) return;
  const auto header = split(line);
  if (header.size() < 4 || line.rfind(kFixedHeader, 0) != 0)
    throw Error(path_.string(), 1, "not a metrics log (header '" + line + "')");
  columns_.assign(header.begin() + 4, header.end());
  for (long number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const auto cells = split(line);
    if (cells.size() != header.size())
      throw Error(path_.string(), number, "expected " + std::to_string(header.size()) + " cells");
    MetricsRow row{cells[0], static_cast<std::int64_t>(parse(cells[1], path_, number)),
                   static_cast<std::int64_t>(parse(cells[2], path_, number)),
                   parse(cells[3], path_, number), {}};
    for (std::size_t c = 0; c < columns_.size(); ++c)
      if (!cells[4 + c].empty()) row.values.emplace_back(columns_[c], parse(cells[4 + c], path_, number));
    if (row.epoch <= up_to_epoch) rows_.push_back(std::move(row));
  }
}

void MetricsLog::append(MetricsRow row) {
  for (const auto& [name, value] : row.values)
    if (std::find(columns_.begin(), columns_.end(), name) == columns_.end()) columns_.push_back(name);
  rows_.push_back(std::move(row));
  write();
}

void MetricsLog::truncate(std::int64_t up_to_epoch) {
  std::erase_if(rows_, [&](const MetricsRow& row) { return row.epoch > up_to_epoch; });
  write();
}

void MetricsLog::write() const {
  std::ostringstream out;
  out << kFixedHeader;
  for (const auto& c : columns_) out << ',' << c;
  out << '\n';
  for (const auto& row : rows_) {
    out << row.stage << ',' << row.epoch << ',' << row.step << ',' << format(row.seconds);
    for (const auto& c : columns_) {
      out << ',';
      const auto it = std::find_if(row.values.begin(), row.values.end(),
                                   [&](const auto& v) { return v.first == c; });
      if (it != row.values.end()) out << format(it->second);
    }
    out << '\n';
  }
  io::write_file_atomically(path_, out.str());
}

}  // namespace dancepro::train
