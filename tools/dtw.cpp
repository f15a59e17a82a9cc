// dtw: exact DTW of a cost matrix from numpy (DESIGN §5.5), for Python users without bindings.
//   dtw --cost C.npy --out PATH.npy [--band R | --band-rad F] [--dtype float64|float32]
// Writes the path as int64 K × 2 (row, col), start → end, and prints the total cost.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "dancepro/align/dtw.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "dancepro/io/tool.hpp"

namespace {

using dancepro::align::CostMatrix;

template <class T>
CostMatrix<T> as_matrix(const dancepro::io::NpyArray& array) {
  const std::vector<T> values = array.to<T>();
  return Eigen::Map<const CostMatrix<T>>(values.data(), array.shape[0], array.shape[1]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Exact DTW with the authors' step rule and tie-breaking (diagonal, then (i, j-1), "
               "then (i-1, j)).\nRows of the cost are motion frames, columns music frames. "
               "Writes the path as int64 K x 2 (row, col) from (0, 0) to the end cell and prints "
               "the total cost."};
  std::string cost_path;
  std::string out_path;
  std::optional<std::int64_t> band;
  std::optional<double> band_rad;
  std::string dtype = "float64";
  app.add_option("--cost", cost_path, "rows x cols cost matrix (.npy, float64 or float32; other "
                 "numeric types are read as float64)")->required();
  app.add_option("--out", out_path, "the path (.npy, int64 K x 2)")->required();
  auto* band_option = app.add_option("--band", band, "Sakoe-Chiba radius in frames: |i - j| <= R");
  app.add_option("--band-rad", band_rad, "librosa's band_rad (global_constraints=True), a fraction "
                 "of min(rows, cols)")->excludes(band_option);
  app.add_option("--dtype", dtype, "accumulate in float64 (default) or float32 (the authors')")
      ->check(CLI::IsMember({"float64", "float32"}));
  app.set_version_flag("--version", DANCEPRO_VERSION);

  return dancepro::io::run_tool(app, argc, argv, [&] {
    const dancepro::io::NpyArray array = dancepro::io::read_npy(cost_path);
    if (array.shape.size() != 2)
      throw dancepro::Error(cost_path, "the cost must be a 2-D array, got " +
                                           std::to_string(array.shape.size()) + "-D");
    const std::int64_t rows = array.shape[0];
    const std::int64_t cols = array.shape[1];

    dancepro::align::DtwOptions options;
    options.accumulation = dtype == "float32" ? dancepro::align::Accumulation::Float32
                                              : dancepro::align::Accumulation::Float64;
    if (band) options.band = dancepro::align::square_band(*band);
    if (band_rad) options.band = dancepro::align::librosa_band(*band_rad, rows, cols);

    dancepro::align::DtwResult result;
    try {
      result = array.dtype == dancepro::io::DType::Float32
                   ? dancepro::align::dtw(as_matrix<float>(array), options)
                   : dancepro::align::dtw(as_matrix<double>(array), options);
    } catch (const dancepro::Error& e) {
      throw dancepro::Error(cost_path, e.message());
    }

    std::vector<std::int64_t> flat;
    flat.reserve(2 * result.path.size());
    for (const auto& step : result.path) {
      flat.push_back(step.row);
      flat.push_back(step.col);
    }
    const std::int64_t shape[] = {static_cast<std::int64_t>(result.path.size()), 2};
    dancepro::io::write_npy<std::int64_t>(out_path, flat, shape);
    // The shortest text that reads back to the same double, as Python's repr prints it.
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, result.total_cost).ptr;
    std::printf("%.*s\n", static_cast<int>(end - text), text);
    return 0;
  });
}
