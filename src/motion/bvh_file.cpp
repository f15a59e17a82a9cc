// BvhFile's accessors, the channel names, and the invariants every BvhFile must keep.
#include <array>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "dancepro/motion/bvh.hpp"

#include "bvh_text_cursor.hpp"

namespace dancepro::motion {
namespace {

constexpr std::array<std::string_view, 6> kChannelNames = {
    "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};

[[noreturn]] void broken(const std::string& what) {
  throw std::invalid_argument("BvhFile invariant broken: " + what);
}

bool is_word(std::string_view name) {
  if (name.empty() || name == "{" || name == "}") return false;
  for (const char c : name) {
    if (std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

}  // namespace

bool is_rotation(ChannelType c) { return c >= ChannelType::Xrotation; }

int axis_of(ChannelType c) { return static_cast<int>(c) % 3; }

std::string_view channel_name(ChannelType c) { return kChannelNames[static_cast<std::size_t>(c)]; }

std::optional<ChannelType> channel_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
    if (detail::is_keyword(name, kChannelNames[i])) return static_cast<ChannelType>(i);
  }
  return std::nullopt;
}

int BvhFile::channel_count() const { return channel_offset(joint_count()); }

int BvhFile::channel_offset(int joint) const {
  int offset = 0;
  for (int j = 0; j < joint; ++j) offset += static_cast<int>(joints[static_cast<std::size_t>(j)].channels.size());
  return offset;
}

std::span<const double> BvhFile::frame(std::int64_t t) const {
  const auto width = static_cast<std::size_t>(channel_count());
  return std::span<const double>(values).subspan(static_cast<std::size_t>(t) * width, width);
}

std::span<double> BvhFile::frame(std::int64_t t) {
  const auto width = static_cast<std::size_t>(channel_count());
  return std::span<double>(values).subspan(static_cast<std::size_t>(t) * width, width);
}

void check_bvh_invariants(const BvhFile& bvh) {
  if (bvh.joints.empty()) broken("no joints");
  std::unordered_set<std::string_view> names;
  // The open ancestors of the joint being checked: in depth-first order a joint's parent is the
  // previous joint or one of its ancestors.
  std::vector<int> path;
  for (int j = 0; j < bvh.joint_count(); ++j) {
    const BvhJoint& joint = bvh.joints[static_cast<std::size_t>(j)];
    const std::string where = "joint " + std::to_string(j) + " '" + joint.name + "': ";
    if (!is_word(joint.name)) broken(where + "a name must be one word");
    if (!names.insert(joint.name).second) broken(where + "duplicate name");
    while (!path.empty() && path.back() != joint.parent) path.pop_back();
    if (joint.parent != -1 && path.empty())
      broken(where + "parent " + std::to_string(joint.parent) + " is not an open ancestor "
             "(joints must be in depth-first order)");
    path.push_back(j);
    if (joint.channels.size() > static_cast<std::size_t>(kMaxBvhChannelsPerJoint))
      broken(where + "more than 6 channels");
    unsigned seen = 0;
    for (const ChannelType c : joint.channels) {
      const unsigned bit = 1u << static_cast<unsigned>(c);
      if (seen & bit) broken(where + "channel " + std::string(channel_name(c)) + " twice");
      seen |= bit;
    }
    if (!joint.offset.allFinite() || (joint.end_site && !joint.end_site->allFinite()))
      broken(where + "non-finite offset");
  }
  if (!(std::isfinite(bvh.frame_time) && bvh.frame_time > 0)) broken("frame_time must be > 0");
  if (bvh.frame_count < 0) broken("negative frame_count");
  const auto channels = static_cast<std::size_t>(bvh.channel_count());
  if (channels == 0 && bvh.frame_count > 0) broken("frames without channels");
  if (bvh.values.size() != static_cast<std::size_t>(bvh.frame_count) * channels)
    broken("values.size() " + std::to_string(bvh.values.size()) + " != frame_count × channels " +
           std::to_string(static_cast<std::size_t>(bvh.frame_count) * channels));
  for (std::size_t i = 0; i < bvh.values.size(); ++i) {
    if (!std::isfinite(bvh.values[i]))
      broken("non-finite value at frame " + std::to_string(i / channels) + ", channel " +
             std::to_string(i % channels));
  }
}

}  // namespace dancepro::motion
