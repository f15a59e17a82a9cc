#include "dancepro/view/viewer_page.hpp"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <regex>
#include <stdexcept>

#include "dancepro/io/base64.hpp"
#include "dancepro/io/gzip.hpp"
#include "dancepro/view/limbs.hpp"
#include "dancepro/view/quantised_positions.hpp"
#include "dancepro/view/viewer_assets.hpp"

namespace dancepro::view {
namespace {

using nlohmann::json;

constexpr std::string_view kDataBlock = R"(<script type="application/json" id="dance-data"></script>)";

// An asset inside an element that ends at "</tag" must not contain that text itself.
void check_inlinable(std::string_view name, std::string_view content, std::string_view tag) {
  std::string text(content);
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  if (text.find("</" + std::string(tag)) != std::string::npos)
    throw std::logic_error("viewer asset " + std::string(name) + " contains </" + std::string(tag) +
                           " and cannot be inlined");
}

// viewer.html with each <link rel="stylesheet" href="F"> and <script src="F"></script> replaced
// by the embedded file F inline.
std::string inline_assets(const std::string& html) {
  static const std::regex reference(R"re(<link rel="stylesheet" href="([^"]+)">|<script src="([^"]+)"></script>)re");
  std::string out;
  auto last = html.cbegin();
  for (std::sregex_iterator it(html.begin(), html.end(), reference), end; it != end; ++it) {
    const std::smatch& m = *it;
    out.append(last, m[0].first);
    const bool style = m[1].matched;
    const std::string name = style ? m[1].str() : m[2].str();
    const std::string_view content = viewer_asset(name);
    check_inlinable(name, content, style ? "style" : "script");
    out += style ? "<style>\n" : "<script>\n";
    out += content;
    out += style ? "</style>" : "</script>";
    last = m[0].second;
  }
  out.append(last, html.cend());
  return out;
}

json dance_json(const EncodedDance& d) {
  json tips = json::array();
  for (const bool tip : d.tips) tips.push_back(tip ? 1 : 0);
  return {{"name", d.name},
          {"frame_time", d.frame_time},
          {"frames", d.frames},
          {"points", d.points},
          {"parents", d.parents},
          {"tips", tips},
          {"limbs", d.limbs.empty() ? json(nullptr) : json(d.limbs)},
          {"origin", {d.origin.x(), d.origin.y(), d.origin.z()}},
          {"box", {{"min", {d.box_min.x(), d.box_min.y(), d.box_min.z()}}, {"max", {d.box_max.x(), d.box_max.y(), d.box_max.z()}}}},
          {"scale", d.scale},
          {"encoding", "gzip-int16-delta-planes"},
          {"first_frame", d.first_frame},
          {"positions", d.positions_base64}};
}

}  // namespace

EncodedDance encode_dance(const std::string& name, const DancePoints& points, std::vector<int> limbs) {
  if (!limbs.empty() && limbs.size() != static_cast<std::size_t>(points.point_count()))
    throw std::invalid_argument("encode_dance: one limb per point, or none");
  EncodedDance dance;
  dance.name = name;
  dance.frame_time = points.frame_time;
  dance.frames = points.frames;
  dance.points = points.names;
  dance.parents = points.parents;
  dance.tips = points.is_tip;
  dance.limbs = std::move(limbs);
  const QuantisedPositions quantised = quantise_positions(points.positions, points.point_count());
  dance.origin = quantised.origin;
  dance.scale = quantised.scale;
  dance.box_min = dance.box_max = points.positions.front();
  for (const Eigen::Vector3d& p : points.positions) {
    dance.box_min = dance.box_min.cwiseMin(p);
    dance.box_max = dance.box_max.cwiseMax(p);
  }
  dance.positions_base64 = io::base64_encode(io::gzip_compress(pack_steps(quantised)));
  for (std::size_t i = 0; i < static_cast<std::size_t>(points.point_count()) * 3; ++i)
    dance.first_frame.push_back(quantised.origin[static_cast<int>(i % 3)] + quantised.scale * quantised.steps[i]);
  return dance;
}

double page_duration(const PageContent& content) {
  double duration = 0;
  for (const EncodedDance& d : content.dances) duration = std::max(duration, d.duration_s());
  return duration;
}

std::string page_data_json(const PageContent& content) {
  if (content.dances.empty()) throw std::invalid_argument("page_data_json: a page needs a dance");
  json data = {{"schema", "dancepro.view"}, {"version", 1}, {"duration_s", page_duration(content)}};
  data["dances"] = json::array();
  for (const EncodedDance& d : content.dances) data["dances"].push_back(dance_json(d));
  data["limb_names"] = json::array();
  for (const std::string_view limb : kLimbNames) data["limb_names"].push_back(std::string(limb));
  if (content.song) {
    const PageSong& s = *content.song;
    data["song"] = {{"name", s.name}, {"mime", s.mime}, {"encoding", s.encoding}, {"duration_s", s.duration_s},
                    {"bytes", s.bytes.size()}, {"src", s.data_url()}};
  } else {
    data["song"] = nullptr;
  }
  data["beats"] = content.beats_s;
  data["tempo_bpm"] = content.tempo_bpm ? json(*content.tempo_bpm) : json(nullptr);
  data["feedback"] = content.feedback ? json::parse(format_feedback(*content.feedback)) : json(nullptr);

  const std::string text = data.dump();
  std::string safe;
  safe.reserve(text.size());
  for (const char c : text) {
    if (c == '<')
      safe += "\\u003c";  // '<' only occurs inside JSON strings, where the escape means the same
    else
      safe += c;
  }
  return safe;
}

std::string viewer_page(const PageContent& content) {
  std::string html = inline_assets(std::string(viewer_asset("viewer.html")));
  const std::size_t block = html.find(kDataBlock);
  if (block == std::string::npos) throw std::logic_error("viewer.html has no empty dance-data block");
  const std::size_t insert_at = block + kDataBlock.find("</script>");
  html.insert(insert_at, page_data_json(content));
  return html;
}

}  // namespace dancepro::view
