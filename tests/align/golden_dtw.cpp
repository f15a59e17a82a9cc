#include "golden_dtw.hpp"

#include <fstream>
#include <stdexcept>

#include "dancepro/io/hashing.hpp"
#include "dancepro/io/npy.hpp"
#include "support/test_paths.hpp"

namespace dancepro::align::test {

std::filesystem::path golden_dtw_dir() { return dancepro::test::shared_dir() / "golden" / "dtw"; }

std::vector<nlohmann::json> golden_dtw_cases() {
  std::ifstream in(golden_dtw_dir() / "golden.json");
  if (!in) throw std::runtime_error("cannot open " + (golden_dtw_dir() / "golden.json").string());
  const nlohmann::json golden = nlohmann::json::parse(in);
  return golden.at("cases").get<std::vector<nlohmann::json>>();
}

nlohmann::json golden_dtw_case(const std::string& name) {
  for (const nlohmann::json& c : golden_dtw_cases())
    if (c.at("name") == name) return c;
  throw std::runtime_error("no golden DTW case " + name);
}

std::uint64_t splitmix64(std::uint64_t& state) {
  const std::uint64_t out = io::splitmix64(state);
  state += io::kSplitmixGamma;
  return out;
}

namespace {

double uniform01(std::uint64_t out) { return static_cast<double>(out >> 11) * 0x1.0p-53; }

template <class T>
CostMatrix<T> generated(const nlohmann::json& matrix) {
  const std::string rule = matrix.at("rule");
  const auto rows = matrix.at("shape")[0].get<std::int64_t>();
  const auto cols = matrix.at("shape")[1].get<std::int64_t>();
  std::uint64_t state = matrix.at("seed").get<std::uint64_t>();
  CostMatrix<T> cost(rows, cols);
  for (std::int64_t i = 0; i < rows; ++i) {  // row-major: C[i][j] is output i·cols + j + 1
    for (std::int64_t j = 0; j < cols; ++j) {
      const std::uint64_t out = splitmix64(state);
      if (rule == "uniform01_f64") cost(i, j) = static_cast<T>(uniform01(out));
      else if (rule == "uniform01_f32") cost(i, j) = static_cast<T>(static_cast<float>(uniform01(out)));
      else if (rule == "int012") cost(i, j) = static_cast<T>((out >> 32) % 3);
      else throw std::runtime_error("unknown golden matrix rule " + rule);
    }
  }
  return cost;
}

}  // namespace

CostMatrix<double> golden_cost(const nlohmann::json& golden_case) {
  const nlohmann::json& matrix = golden_case.at("matrix");
  if (!matrix.contains("file")) return generated<double>(matrix);
  const io::NpyArray array = io::read_npy(golden_dtw_dir() / matrix.at("file").get<std::string>());
  const std::vector<double> values = array.to<double>();
  return Eigen::Map<const CostMatrix<double>>(values.data(), array.shape.at(0), array.shape.at(1));
}

CostMatrix<float> golden_cost_f32(const nlohmann::json& golden_case) {
  if (golden_case.at("matrix").at("rule") != "uniform01_f32")
    throw std::runtime_error("golden case " + golden_case.at("name").get<std::string>() +
                             " is not a float32 matrix");
  return generated<float>(golden_case.at("matrix"));
}

Path golden_path(const std::string& file_name) {
  const io::NpyArray array = io::read_npy(golden_dtw_dir() / file_name);
  const std::vector<std::int64_t> values = array.to<std::int64_t>();
  Path path(values.size() / 2);
  for (std::size_t k = 0; k < path.size(); ++k) path[k] = {values[2 * k], values[2 * k + 1]};
  return path;
}

}  // namespace dancepro::align::test
