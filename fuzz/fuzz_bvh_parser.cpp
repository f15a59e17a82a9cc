// libFuzzer target for the BVH reader (DESIGN §2: `clang` + `libfuzzer-14-dev`; the `fuzz` preset
// builds with ASan + UBSan). Any input must either parse or throw dancepro::Error — never crash,
// hang, leak or trip a sanitizer — and whatever parses must survive the writer: formatted at
// shortest round-trip precision it reads back to the same hierarchy and bit-identical values.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/bvh.hpp"

namespace {

bool same_joints(const dancepro::motion::BvhFile& a, const dancepro::motion::BvhFile& b) {
  if (a.joints.size() != b.joints.size()) return false;
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    const auto& x = a.joints[j];
    const auto& y = b.joints[j];
    if (x.name != y.name || x.parent != y.parent || x.offset != y.offset || x.channels != y.channels ||
        x.end_site.has_value() != y.end_site.has_value() || (x.end_site && *x.end_site != *y.end_site))
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dancepro::motion::BvhFile bvh;
  try {
    bvh = dancepro::motion::parse_bvh(text, "<fuzz>");
  } catch (const dancepro::Error&) {
    return 0;  // bad input, reported as it should be
  }
  // Round trip: a parsed file is valid, so the writer must accept it and the reader its output.
  const std::string written =
      dancepro::motion::format_bvh(bvh, {.decimals = dancepro::motion::kShortestRoundTrip});
  const dancepro::motion::BvhFile back = dancepro::motion::parse_bvh(written, "<rewritten>");
  if (!same_joints(bvh, back) || back.frame_time != bvh.frame_time ||
      back.frame_count != bvh.frame_count || back.values != bvh.values)
    std::abort();
  return 0;
}
