// inspect: what a BVH file holds — joints, channels, frames, rate, duration — as text or JSON,
// and optionally the file written back by dancepro's writer (a check that it round-trips, or a
// clean-up of a file another exporter wrote).
//
//   inspect FILE.bvh [--json] [--rewrite OUT.bvh [--decimals N]]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dancepro/io/tool.hpp"
#include "dancepro/motion/bvh.hpp"

namespace {

using dancepro::motion::BvhFile;
using dancepro::motion::BvhJoint;

std::string channel_list(const BvhJoint& joint) {
  std::string text;
  for (const auto c : joint.channels) {
    if (!text.empty()) text += ' ';
    text += dancepro::motion::channel_name(c);
  }
  return text;
}

int end_site_count(const BvhFile& bvh) {
  int count = 0;
  for (const BvhJoint& joint : bvh.joints) count += joint.end_site ? 1 : 0;
  return count;
}

nlohmann::json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json summary_json(const std::string& path, const BvhFile& bvh) {
  nlohmann::json joints = nlohmann::json::array();
  for (const BvhJoint& joint : bvh.joints) {
    nlohmann::json channels = nlohmann::json::array();
    for (const auto c : joint.channels) channels.push_back(dancepro::motion::channel_name(c));
    joints.push_back({{"name", joint.name},
                      {"parent", joint.parent},
                      {"offset", vector_json(joint.offset)},
                      {"channels", channels},
                      {"end_site", joint.end_site ? vector_json(*joint.end_site) : nlohmann::json()}});
  }
  return {{"file", path},
          {"joints", joints},
          {"channels", bvh.channel_count()},
          {"frames", bvh.frame_count},
          {"frame_time", bvh.frame_time},
          {"fps", bvh.fps()},
          {"duration", bvh.duration()}};
}

void print_summary(const std::string& path, const BvhFile& bvh) {
  int roots = 0;
  for (const BvhJoint& joint : bvh.joints) roots += joint.parent < 0 ? 1 : 0;
  std::printf("%s\n", path.c_str());
  std::printf("joints: %d (%d root%s, %d End Sites)\n", bvh.joint_count(), roots,
              roots == 1 ? "" : "s", end_site_count(bvh));
  std::printf("channels: %d per frame\n", bvh.channel_count());
  std::printf("frames: %lld at %.3f fps (Frame Time %g s), duration %.3f s\n",
              static_cast<long long>(bvh.frame_count), bvh.fps(), bvh.frame_time, bvh.duration());
  std::vector<int> depth(bvh.joints.size(), 0);
  for (std::size_t j = 0; j < bvh.joints.size(); ++j) {
    const BvhJoint& joint = bvh.joints[j];
    if (joint.parent >= 0) depth[j] = depth[static_cast<std::size_t>(joint.parent)] + 1;
    const std::string name = std::string(2 * static_cast<std::size_t>(depth[j]), ' ') + joint.name;
    std::printf("%4zu  %-28s %s%s\n", j, name.c_str(), channel_list(joint).c_str(),
                joint.end_site ? "  (End Site)" : "");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Show what a BVH file holds: joints, channels, frames, rate, duration."};
  std::string input;
  bool json = false;
  std::string rewrite;
  int decimals = 6;
  app.add_option("FILE", input, "BVH file")->required()->check(CLI::ExistingFile);
  app.add_flag("--json", json, "print the summary as JSON");
  app.add_option("--rewrite", rewrite, "write the file back with dancepro's writer (atomically)");
  app.add_option("--decimals", decimals, "digits after the point for --rewrite's MOTION values, or -1 "
                                         "for the shortest text that reads back exactly")
      ->check(CLI::Range(-1, 17));
  return dancepro::io::run_tool(app, argc, argv, [&] {
    const BvhFile bvh = dancepro::motion::read_bvh(input);
    if (json)
      std::printf("%s\n", summary_json(input, bvh).dump(2).c_str());
    else
      print_summary(input, bvh);
    if (!rewrite.empty()) dancepro::motion::write_bvh(rewrite, bvh, {.decimals = decimals});
    return 0;
  });
}
