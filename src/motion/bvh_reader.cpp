// The BVH reader: the HIERARCHY block word by word, the MOTION header, then the frames line by
// line (bvh_frames_reader.cpp). Strict: anything it does not understand is a dancepro::Error at
// the line where it is.
#include "dancepro/motion/bvh.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "bvh_frames_reader.hpp"
#include "bvh_text_cursor.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::motion {
namespace {

using detail::BvhTextCursor;
using detail::is_keyword;
using detail::in_quotes;

// A joint whose '{' has been read but not its '}'.
struct OpenJoint {
  int index;
  long line;  // of its name, for "opened at line L"
  bool has_offset = false;
  bool has_channels = false;
  bool has_children = false;  // a child JOINT or the End Site has been read
};

class HierarchyReader {
 public:
  explicit HierarchyReader(BvhTextCursor& cursor) : cursor_(cursor) {}

  // Reads from after "HIERARCHY" through "MOTION".
  std::vector<BvhJoint> read() {
    for (;;) {
      const std::string_view word = cursor_.next_word();
      if (is_keyword(word, "ROOT")) {
        open_joint(-1, "ROOT");
        read_open_joints();
      } else if (is_keyword(word, "MOTION")) {
        break;
      } else if (word.empty()) {
        cursor_.fail("truncated file: the text ends before the MOTION block");
      } else if (word == "}") {
        cursor_.fail("unbalanced braces: '}' without a matching '{'");
      } else if (word == "{") {
        cursor_.fail("unbalanced braces: '{' outside any ROOT");
      } else {
        cursor_.fail("unknown keyword " + in_quotes(word) + " (expected ROOT or MOTION)");
      }
    }
    if (joints_.empty()) cursor_.fail("empty hierarchy: no ROOT before MOTION");
    return std::move(joints_);
  }

 private:
  void open_joint(int parent, std::string_view keyword) {
    const std::string_view name = cursor_.next_word();
    if (name.empty() || name == "{" || name == "}")
      cursor_.fail(std::string(keyword) + " without a name");
    const auto [first, inserted] = first_line_of_name_.emplace(name, cursor_.line());
    if (!inserted)
      cursor_.fail("duplicate joint name " + in_quotes(name) + " (first at line " +
                   std::to_string(first->second) + ")");
    const long line = cursor_.line();
    cursor_.expect("{", "after " + std::string(keyword) + " " + in_quotes(name));
    BvhJoint joint;
    joint.name = std::string(name);
    joint.parent = parent;
    joints_.push_back(std::move(joint));
    open_.push_back({static_cast<int>(joints_.size()) - 1, line});
  }

  // Reads joint bodies until the ROOT just opened is closed.
  void read_open_joints() {
    while (!open_.empty()) {
      const std::string_view word = cursor_.next_word();
      OpenJoint& top = open_.back();
      const std::string name = in_quotes(joints_[static_cast<std::size_t>(top.index)].name);
      if (word.empty()) {
        cursor_.fail("unbalanced braces: the text ends inside joint " + name + " (opened at line " +
                     std::to_string(top.line) + ")");
      } else if (is_keyword(word, "OFFSET")) {
        if (top.has_offset) cursor_.fail("second OFFSET in joint " + name);
        if (top.has_children) cursor_.fail("OFFSET of joint " + name + " after its children");
        joints_[static_cast<std::size_t>(top.index)].offset = read_vector("OFFSET of joint " + name);
        top.has_offset = true;
      } else if (is_keyword(word, "CHANNELS")) {
        if (top.has_channels) cursor_.fail("second CHANNELS in joint " + name);
        if (top.has_children) cursor_.fail("CHANNELS of joint " + name + " after its children");
        read_channels(joints_[static_cast<std::size_t>(top.index)], name);
        top.has_channels = true;
      } else if (is_keyword(word, "JOINT")) {
        require_offset_and_channels(top, name, "JOINT");
        top.has_children = true;
        open_joint(top.index, "JOINT");  // invalidates `top`
      } else if (is_keyword(word, "End")) {
        require_offset_and_channels(top, name, "End Site");
        top.has_children = true;
        read_end_site(joints_[static_cast<std::size_t>(top.index)], name);
      } else if (word == "}") {
        require_offset_and_channels(top, name, "'}'");
        open_.pop_back();
      } else if (word == "{") {
        cursor_.fail("unbalanced braces: '{' without a JOINT in joint " + name);
      } else {
        cursor_.fail("unknown keyword " + in_quotes(word) + " in joint " + name);
      }
    }
  }

  void require_offset_and_channels(const OpenJoint& joint, const std::string& name,
                                   std::string_view next) {
    if (!joint.has_offset)
      cursor_.fail("joint " + name + " has no OFFSET before " + std::string(next));
    if (!joint.has_channels)
      cursor_.fail("joint " + name + " has no CHANNELS before " + std::string(next));
  }

  Eigen::Vector3d read_vector(const std::string& what) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = cursor_.next_number(what);
    return v;
  }

  void read_channels(BvhJoint& joint, const std::string& name) {
    const std::string what = "CHANNELS of joint " + name;
    const auto count = cursor_.next_integer(
        what, 0, kMaxBvhChannelsPerJoint,
        "absurd channel count (a joint has at most " + std::to_string(kMaxBvhChannelsPerJoint) +
            " channels)");
    unsigned seen = 0;
    for (std::int64_t i = 0; i < count; ++i) {
      const std::string_view word = cursor_.next_word();
      const auto channel = channel_from_name(word);
      if (!channel)
        cursor_.fail(what + " lists " + std::to_string(i) + " of its " + std::to_string(count) +
                     " channels, then " + (word.empty() ? "the text ends" : in_quotes(word)) +
                     ", which is no channel name");
      const unsigned bit = 1u << static_cast<unsigned>(*channel);
      if (seen & bit)
        cursor_.fail("channel " + std::string(channel_name(*channel)) + " twice in " + what);
      seen |= bit;
      joint.channels.push_back(*channel);
    }
  }

  void read_end_site(BvhJoint& joint, const std::string& name) {
    cursor_.expect("Site", "after 'End'");
    if (joint.end_site) cursor_.fail("second End Site in joint " + name);
    cursor_.expect("{", "after End Site");
    cursor_.expect("OFFSET", "in the End Site of joint " + name);
    joint.end_site = read_vector("End Site OFFSET of joint " + name);
    cursor_.expect("}", "after the End Site OFFSET of joint " + name);
  }

  BvhTextCursor& cursor_;
  std::vector<BvhJoint> joints_;
  std::vector<OpenJoint> open_;
  std::unordered_map<std::string_view, long> first_line_of_name_;
};

// "Frames: N" and "Frame Time: T", after MOTION; leaves the cursor at the first frame line.
// Returns the line of "Frames:".
long read_motion_header(BvhTextCursor& cursor, BvhFile& bvh) {
  if (cursor.peek_word().empty()) cursor.fail("truncated MOTION block: no 'Frames:' line");
  cursor.expect("Frames:", "after MOTION");
  const long frames_line = cursor.line();
  bvh.frame_count = cursor.next_integer("Frames:", 0, kMaxBvhFrames,
                                        "absurd frame count (at most " +
                                            std::to_string(kMaxBvhFrames) + ")");
  if (cursor.peek_word().empty()) cursor.fail("truncated MOTION block: no 'Frame Time:' line");
  cursor.expect("Frame", "after the Frames: line");
  cursor.expect("Time:", "after 'Frame'");
  const std::string_view word = cursor.peek_word();
  bvh.frame_time = cursor.next_number("Frame Time:");
  if (bvh.frame_time <= 0) cursor.fail("Frame Time must be > 0, found " + in_quotes(word));
  cursor.finish_line("Frame Time");
  return frames_line;
}

}  // namespace

BvhFile parse_bvh(std::string_view text, const std::string& source) {
  // A UTF-8 byte order mark, as some Windows exporters write.
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  BvhTextCursor cursor(text, source);
  if (cursor.peek_word().empty()) cursor.fail("empty file: expected HIERARCHY");
  cursor.expect("HIERARCHY", "at the start of a BVH file");

  BvhFile bvh;
  bvh.joints = HierarchyReader(cursor).read();
  const long frames_line = read_motion_header(cursor, bvh);
  detail::read_frames(cursor, bvh.channel_count(), bvh.frame_count, frames_line, bvh.values);
  return bvh;
}

BvhFile read_bvh(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(source.c_str(), "rb"),
                                                             &std::fclose);
  if (!file) throw Error(source, std::string("cannot open: ") + std::strerror(errno));
  // One read of the whole file, so that the parser runs over memory.
  std::string text;
  std::error_code size_error;
  const auto size = std::filesystem::file_size(path, size_error);
  if (!size_error) text.resize(static_cast<std::size_t>(size));
  std::size_t got = std::fread(text.data(), 1, text.size(), file.get());
  text.resize(got);
  // Files that grow while read (or report no size, as pipes do) are read to their end.
  char chunk[1 << 16];
  while (const std::size_t n = std::fread(chunk, 1, sizeof chunk, file.get())) text.append(chunk, n);
  if (std::ferror(file.get())) throw Error(source, std::string("read failed: ") + std::strerror(errno));
  return parse_bvh(text, source);
}

}  // namespace dancepro::motion
