// BVH files as written: the hierarchy (joints, offsets, channels in file order, End Sites) and the
// MOTION block as raw channel values. This is the lossless, editable form — `Motion`
// (motion.hpp) is the working form in one convention. read → write → read is exact to the
// printed precision, and the writer keeps hierarchy, channel orders and End Sites.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dancepro::motion {

enum class ChannelType : std::uint8_t {
  Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation
};

bool is_rotation(ChannelType c);
int axis_of(ChannelType c);  // 0 = x, 1 = y, 2 = z
std::string_view channel_name(ChannelType c);

struct BvhJoint {
  std::string name;
  int parent = -1;                          // index into BvhFile::joints; -1 for a root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // file units
  std::vector<ChannelType> channels;        // in file order
  std::optional<Eigen::Vector3d> end_site;  // the End Site offset, if the joint has one
};

struct BvhFile {
  std::vector<BvhJoint> joints;  // depth-first file order: every parent precedes its children
  double frame_time = 1.0 / 60;  // seconds
  std::int64_t frame_count = 0;
  // frame_count × channel_count() values, row-major, exactly as the MOTION block holds them
  // (rotations in degrees, positions in file units).
  std::vector<double> values;

  int channel_count() const;
  // Index of the first channel of joint j within a frame row.
  int channel_offset(int joint) const;
  std::span<const double> frame(std::int64_t t) const;
  double fps() const { return 1.0 / frame_time; }
};

// Parses BVH text. `source` names it in errors, which are dancepro::Error with the 1-based line:
// unbalanced braces, unknown keyword, bad CHANNELS, non-numeric or non-finite values, too few or
// too many values for the channels, a truncated MOTION block, a Frames count mismatch,
// Frame Time <= 0, an empty hierarchy, duplicate joint names, absurd counts. Accepts any channel
// order, tabs/spaces/CRLF, exponent notation and a missing final newline.
BvhFile parse_bvh(std::string_view text, const std::string& source = "<bvh>");
BvhFile read_bvh(const std::filesystem::path& path);

struct BvhWriteOptions {
  int decimals = 6;  // digits after the point for MOTION values (the AIST++ files use 6)
};

// Formats in the layout Blender's importer reads (tabs for indentation, "End Site", one frame per
// line, "Frame Time:" with enough digits to round-trip).
std::string format_bvh(const BvhFile& bvh, const BvhWriteOptions& options = {});
// Writes atomically (io/atomic_file.hpp): the target is complete or absent.
void write_bvh(const std::filesystem::path& path, const BvhFile& bvh,
               const BvhWriteOptions& options = {});

}  // namespace dancepro::motion
