// The BVH writer. Blender's importer (io_anim_bvh/import_bvh.py) reads by lines, not words: after
// a ROOT/JOINT line it skips one line ("{") and takes the next as OFFSET and the one after as
// CHANNELS, and it wants "Frames: N" and "Frame Time: T" as lines of exactly 2 and 3 words. So
// every keyword here gets its own line, in that order, as in the AIST++ files themselves.
#include <charconv>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "dancepro/io/atomic_file.hpp"
#include "dancepro/motion/bvh.hpp"

namespace dancepro::motion {
namespace {

// Large enough for any double in fixed notation with 17 decimals (309 digits + sign, point, 17).
constexpr std::size_t kNumberBuffer = 352;

void append_fixed(std::string& out, double v, int decimals) {
  char buffer[kNumberBuffer];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, decimals);
  out.append(buffer, result.ptr);
}

void append_shortest(std::string& out, double v) {
  char buffer[kNumberBuffer];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

// "%.6f" when it reads back to `v` exactly (the AIST++ offsets and Frame Time), else the shortest
// text that does: hierarchy numbers and Frame Time never lose a bit.
void append_exact(std::string& out, double v) {
  char buffer[kNumberBuffer];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 6);
  double back = 0;
  std::from_chars(buffer, result.ptr, back);
  if (back == v)
    out.append(buffer, result.ptr);
  else
    append_shortest(out, v);
}

void append_vector(std::string& out, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    append_exact(out, v[i]);
  }
}

void append_line_start(std::string& out, std::size_t depth) { out.append(depth, '\t'); }

void append_joint_open(std::string& out, const BvhJoint& joint, std::size_t depth) {
  append_line_start(out, depth);
  out += joint.parent < 0 ? "ROOT " : "JOINT ";
  out += joint.name;
  out += '\n';
  append_line_start(out, depth);
  out += "{\n";
  append_line_start(out, depth + 1);
  out += "OFFSET";
  append_vector(out, joint.offset);
  out += '\n';
  // Blender takes the line after OFFSET as CHANNELS, so it is written even with no channels.
  append_line_start(out, depth + 1);
  out += "CHANNELS ";
  out += std::to_string(joint.channels.size());
  for (const ChannelType c : joint.channels) {
    out += ' ';
    out += channel_name(c);
  }
  out += '\n';
}

void append_joint_close(std::string& out, const BvhJoint& joint, std::size_t depth) {
  if (joint.end_site) {
    append_line_start(out, depth + 1);
    out += "End Site\n";
    append_line_start(out, depth + 1);
    out += "{\n";
    append_line_start(out, depth + 2);
    out += "OFFSET";
    append_vector(out, *joint.end_site);
    out += '\n';
    append_line_start(out, depth + 1);
    out += "}\n";
  }
  append_line_start(out, depth);
  out += "}\n";
}

void append_hierarchy(std::string& out, const std::vector<BvhJoint>& joints) {
  out += "HIERARCHY\n";
  // The joints are in depth-first order (check_bvh_invariants), so walking them in index order
  // with a stack of open ancestors writes each subtree inside its parent's braces.
  std::vector<int> open;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    while (!open.empty() && open.back() != joints[j].parent) {
      append_joint_close(out, joints[static_cast<std::size_t>(open.back())], open.size() - 1);
      open.pop_back();
    }
    append_joint_open(out, joints[j], open.size());
    open.push_back(static_cast<int>(j));
  }
  while (!open.empty()) {
    append_joint_close(out, joints[static_cast<std::size_t>(open.back())], open.size() - 1);
    open.pop_back();
  }
}

}  // namespace

std::string format_bvh(const BvhFile& bvh, const BvhWriteOptions& options) {
  check_bvh_invariants(bvh);
  const int decimals = options.decimals;
  if (decimals != kShortestRoundTrip && (decimals < 0 || decimals > 17))
    throw std::invalid_argument("BvhWriteOptions::decimals must be 0–17 or kShortestRoundTrip, got " +
                                std::to_string(decimals));

  std::string out;
  // About 8 bytes per value at 6 decimals for AIST++ angles ("-12.345678 "), plus the hierarchy.
  const std::size_t per_value = decimals == kShortestRoundTrip ? 20 : static_cast<std::size_t>(decimals) + 6;
  out.reserve(bvh.joints.size() * 160 + bvh.values.size() * per_value + 64);
  append_hierarchy(out, bvh.joints);

  out += "MOTION\nFrames: ";
  out += std::to_string(bvh.frame_count);
  out += "\nFrame Time: ";
  append_exact(out, bvh.frame_time);
  out += '\n';

  const auto width = static_cast<std::size_t>(bvh.channel_count());
  for (std::int64_t t = 0; t < bvh.frame_count; ++t) {
    const double* row = bvh.values.data() + static_cast<std::size_t>(t) * width;
    for (std::size_t c = 0; c < width; ++c) {
      if (c > 0) out += ' ';
      if (decimals == kShortestRoundTrip)
        append_shortest(out, row[c]);
      else
        append_fixed(out, row[c], decimals);
    }
    out += '\n';
  }
  return out;
}

void write_bvh(const std::filesystem::path& path, const BvhFile& bvh, const BvhWriteOptions& options) {
  io::write_file_atomically(path, format_bvh(bvh, options));
}

}  // namespace dancepro::motion
