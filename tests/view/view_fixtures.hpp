// What the view suite's tests share: the dances and songs they use, the `view` tool run as a user
// runs it, and the data block of a page read back.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dancepro::view::test {

// A val-split dance and its song (../shared/data/aistpp): 480 frames at 60 fps.
std::filesystem::path val_dance();
std::filesystem::path val_song();
// The shipped sample (data/samples): a dance and its song.
std::filesystem::path sample_dance();
std::filesystem::path sample_song();
// tests/view/data/feedback_example.json (a feedback file for val_dance()).
std::filesystem::path example_feedback();

// `bvh` resampled to `fps` (motion::resample) and written to `out`; returns `out`.
std::filesystem::path write_resampled(const std::filesystem::path& bvh, double fps, const std::filesystem::path& out);

struct ToolRun {
  int code = -1;
  std::string output;
};
// build/bin/view with `arguments`, each quoted for the shell.
ToolRun run_view(const std::vector<std::string>& arguments);

std::string read_text(const std::filesystem::path& path);

// The JSON of a page's data block.
nlohmann::json page_data(const std::string& html);
// A data block dance's positions, decoded as the page decodes them (base64, gzip, steps,
// origin + scale · q), frames × points.
std::vector<Eigen::Vector3d> decoded_positions(const nlohmann::json& dance);

// The largest |coordinate| of `positions`.
double largest_coordinate(const std::vector<Eigen::Vector3d>& positions);

}  // namespace dancepro::view::test
