// BVH files as written: the hierarchy (joints, offsets, channels in file order, End Sites) and the
// MOTION block as raw channel values. This is the lossless, editable form — `Motion`
// (motion.hpp) is the working form in one convention. read → write → read is exact to the
// printed precision, and the writer keeps hierarchy, channel orders and End Sites.
//
// Nothing here interprets the channels: Euler angles stay in degrees and in the file's order,
// positions in file units. Converting to rotations is motion_from_bvh's job (motion.hpp).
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
// "Xposition" … "Zrotation", as the writer prints them.
std::string_view channel_name(ChannelType c);
// The channel called `name`, compared case-insensitively as Blender's importer does; nullopt if
// `name` is no channel.
std::optional<ChannelType> channel_from_name(std::string_view name);

struct BvhJoint {
  std::string name;                         // one word: no whitespace, never "{" or "}"
  int parent = -1;                          // index into BvhFile::joints; -1 for a root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // file units
  std::vector<ChannelType> channels;        // in file order, at most 6, none twice
  std::optional<Eigen::Vector3d> end_site;  // the End Site offset, if the joint has one
};

struct BvhFile {
  // Depth-first file order: every parent precedes its children, and a joint's subtree is
  // contiguous. Several roots are allowed (each a ROOT block).
  std::vector<BvhJoint> joints;
  double frame_time = 1.0 / 60;  // seconds, > 0
  std::int64_t frame_count = 0;
  // frame_count × channel_count() values, row-major, exactly as the MOTION block holds them
  // (rotations in degrees, positions in file units). Joint j's channels occupy
  // [channel_offset(j), channel_offset(j) + joints[j].channels.size()) of each row.
  std::vector<double> values;

  int joint_count() const { return static_cast<int>(joints.size()); }
  int channel_count() const;
  // Index of the first channel of joint j within a frame row.
  int channel_offset(int joint) const;
  // Frame t's channel_count() values, t in [0, frame_count).
  std::span<const double> frame(std::int64_t t) const;
  std::span<double> frame(std::int64_t t);
  double fps() const { return 1.0 / frame_time; }
  // frame_count × frame_time, in seconds (each frame lasts one frame time).
  double duration() const { return static_cast<double>(frame_count) * frame_time; }
};

// Limits of the reader, so that a corrupt count is an error rather than a huge allocation.
inline constexpr int kMaxBvhChannelsPerJoint = 6;
inline constexpr std::int64_t kMaxBvhFrames = 100'000'000;  // 19 days at 60 fps

// Parses BVH text. `source` names it in errors, which are dancepro::Error with the 1-based line:
// unbalanced braces, unknown keyword, bad CHANNELS, non-numeric or non-finite values, too few or
// too many values for the channels, a truncated MOTION block, a Frames count mismatch,
// Frame Time <= 0, an empty hierarchy, duplicate joint names, absurd counts. Accepts any channel
// order, tabs/spaces/CRLF, exponent notation, a leading '+', a UTF-8 byte order mark, blank
// lines, and a missing final newline. Keywords and channel names are case-insensitive (as in
// Blender's importer); within a joint, OFFSET and CHANNELS come once each, before its child
// joints and End Site. Each frame is one line.
BvhFile parse_bvh(std::string_view text, const std::string& source = "<bvh>");
// Reads the whole file and parses it; errors name the path.
BvhFile read_bvh(const std::filesystem::path& path);

// Throws std::invalid_argument naming the first broken invariant of the struct comments above
// (names, parent order, channels, frame_time, values.size(), finite numbers). A BvhFile that
// parse_bvh returned always passes; format_bvh checks this first, since breaking it is a
// programming error, not bad input.
void check_bvh_invariants(const BvhFile& bvh);

// BvhWriteOptions::decimals value that prints each value with the fewest digits that read back
// to the same double (lossless, but not fixed-width).
inline constexpr int kShortestRoundTrip = -1;

struct BvhWriteOptions {
  // Digits after the point for MOTION values, 0–17 (the AIST++ files use 6, the amateur
  // files 4), or kShortestRoundTrip.
  int decimals = 6;
};

// Formats in the layout Blender's importer reads (it goes by lines: the name line, then "{",
// then OFFSET, then CHANNELS; tabs for indentation, "End Site", one frame per line,
// "Frames: N", "Frame Time: T"). OFFSETs and Frame Time are printed "%.6f" when that reads back
// to the same double (true of every file written with 6 decimals), else shortest round-trip,
// so they are always exact. A joint's End Site is written after its child joints.
std::string format_bvh(const BvhFile& bvh, const BvhWriteOptions& options = {});
// Writes atomically (io/atomic_file.hpp): the target is complete or absent.
void write_bvh(const std::filesystem::path& path, const BvhFile& bvh,
               const BvhWriteOptions& options = {});

}  // namespace dancepro::motion
