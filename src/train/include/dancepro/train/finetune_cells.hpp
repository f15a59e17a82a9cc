// The fine-tuning alignments of a run's train copies, computed once by the alignment network and
// kept in the run directory (finetune_paths.safetensors) as their cells (row, col): a DTW path's
// cells, or for W/O DTW one best match per music frame. The file names the copies it was made for
// and the method, so that a changed set or method is computed anew, and another run of the same
// copies and method can reuse it (finetune.paths_file).
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dancepro/align/path.hpp"
#include "dancepro/data/training_set.hpp"
#include "dancepro/train/alignment_paths.hpp"

namespace dancepro::train {

using Cells = std::vector<align::Path>;  // per copy; a "path" of best matches is not monotone

// Best matches as cells (rows[j], j), and back.
Cells cells_of(std::span<const BestMatches> matches);
std::vector<BestMatches> matches_of(const Cells& cells);

// Writes `cells` of `set`'s copies made by `method` ("dtw" or "best_match") from `model`.
void write_cells(const std::filesystem::path& path, const Cells& cells, const data::TrainingSet& set,
                 const std::string& model, const std::string& method);

// The stored cells, if `path` exists and holds exactly `set`'s copies made by `method` (files
// written before the method was recorded hold DTW paths).
std::optional<Cells> read_cells(const std::filesystem::path& path, const data::TrainingSet& set,
                                const std::string& method);

}  // namespace dancepro::train
