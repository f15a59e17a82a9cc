// The DTW goldens in ../shared/golden/dtw (golden README "dtw/"): the cases of golden.json, their
// cost matrices (stored, or regenerated with the README's splitmix64 rules) and reference paths.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dancepro/align/cost_matrix.hpp"
#include "dancepro/align/path.hpp"

namespace dancepro::align::test {

std::filesystem::path golden_dtw_dir();
// Every case of golden.json, in file order.
std::vector<nlohmann::json> golden_dtw_cases();
nlohmann::json golden_dtw_case(const std::string& name);

// splitmix64 (golden README): advances `state` and returns the next output.
std::uint64_t splitmix64(std::uint64_t& state);

// The case's cost matrix: its .C.npy when stored, else regenerated from "matrix".
CostMatrix<double> golden_cost(const nlohmann::json& golden_case);
// The float32 matrix of a "uniform01_f32" case.
CostMatrix<float> golden_cost_f32(const nlohmann::json& golden_case);

// A reference path file of the case (K × 2 int64), e.g. golden_case["path"].
Path golden_path(const std::string& file_name);

}  // namespace dancepro::align::test
