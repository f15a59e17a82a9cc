#include "view_fixtures.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "dancepro/io/base64.hpp"
#include "dancepro/io/gzip.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/motion.hpp"
#include "dancepro/motion/resample.hpp"
#include "dancepro/view/quantised_positions.hpp"
#include "support/test_paths.hpp"

namespace dancepro::view::test {

namespace fs = std::filesystem;

fs::path val_dance() { return dancepro::test::shared_dir() / "data/aistpp/bvh/gLH_sBM_cAll_d17_mLH4_ch01.bvh"; }
fs::path val_song() { return dancepro::test::shared_dir() / "data/aistpp/music/mLH4.mp3"; }
fs::path sample_dance() { return dancepro::test::source_dir() / "data/samples/gHO_sBM_cAll_d20_mHO5_ch02.bvh"; }
fs::path sample_song() { return dancepro::test::source_dir() / "data/samples/mHO5.mp3"; }
fs::path example_feedback() { return dancepro::test::source_dir() / "tests/view/data/feedback_example.json"; }

fs::path write_resampled(const fs::path& bvh, double fps, const fs::path& out) {
  const motion::BvhFile file = motion::read_bvh(bvh);
  const motion::Motion resampled = motion::resample(motion::motion_from_bvh(file), fps);
  motion::write_bvh(out, motion::bvh_from_motion(resampled, file));
  return out;
}

ToolRun run_view(const std::vector<std::string>& arguments) {
  std::string command = dancepro::test::tool_path("view").string();
  for (const std::string& argument : arguments) command += " '" + argument + "'";
  ToolRun run;
  run.code = dancepro::test::run_command(command, &run.output);
  return run;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json page_data(const std::string& html) {
  const std::string open = R"(<script type="application/json" id="dance-data">)";
  const std::size_t begin = html.find(open);
  if (begin == std::string::npos) throw std::runtime_error("the page has no data block");
  const std::size_t start = begin + open.size();
  const std::size_t end = html.find("</script>", start);
  return nlohmann::json::parse(html.substr(start, end - start));
}

std::vector<Eigen::Vector3d> decoded_positions(const nlohmann::json& dance) {
  const std::vector<std::uint8_t> packed = io::gzip_decompress(io::base64_decode(dance["positions"].get<std::string>()));
  QuantisedPositions q;
  q.frames = dance["frames"].get<int>();
  q.points = static_cast<int>(dance["points"].size());
  q.origin = {dance["origin"][0].get<double>(), dance["origin"][1].get<double>(), dance["origin"][2].get<double>()};
  q.scale = dance["scale"].get<double>();
  q.steps = unpack_steps(packed, q.frames, q.points);
  return dequantise_positions(q);
}

double largest_coordinate(const std::vector<Eigen::Vector3d>& positions) {
  double largest = 0;
  for (const Eigen::Vector3d& p : positions) largest = std::max(largest, p.cwiseAbs().maxCoeff());
  return largest;
}

}  // namespace dancepro::view::test
