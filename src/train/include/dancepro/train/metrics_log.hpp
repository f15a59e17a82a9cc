// metrics.csv of a run directory: one row per epoch — where the run stood, the epoch's mean
// training losses, and the validation metrics when it validated (empty cells otherwise).
//
// Columns: stage, epoch, step, seconds, then every value name in the order it first appeared
// (e.g. train_loss, frames_per_s, val_time_error). The file is rewritten atomically after each
// row, so it is always complete; a resumed run first drops the rows a killed run wrote after its
// last checkpoint, so that every epoch appears once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace dancepro::train {

struct MetricsRow {
  std::string stage;
  std::int64_t epoch = 0;  // epochs finished, 1-based
  std::int64_t step = 0;   // optimiser steps taken
  double seconds = 0;      // training wall time so far
  std::vector<std::pair<std::string, double>> values;
};

class MetricsLog {
 public:
  explicit MetricsLog(std::filesystem::path path);

  // Reads the existing file, if any, keeping the rows up to and including epoch `up_to_epoch`.
  // Throws dancepro::Error for a file that is not a metrics log.
  void resume(std::int64_t up_to_epoch);
  // Appends a row and rewrites the file.
  void append(MetricsRow row);
  // Keeps the rows up to and including epoch `up_to_epoch` and rewrites the file (a run that
  // diverged goes back to its last good checkpoint).
  void truncate(std::int64_t up_to_epoch);

  const std::vector<MetricsRow>& rows() const { return rows_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  void write() const;

  std::filesystem::path path_;
  std::vector<std::string> columns_;  // value names, in order of first appearance
  std::vector<MetricsRow> rows_;
};

}  // namespace dancepro::train
