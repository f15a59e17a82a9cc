// The `view` page: web/viewer/viewer.html with its stylesheet and scripts inlined (viewer_assets.hpp)
// and its data block filled in — one self-contained HTML file that needs no network to play.
//
// The data block is JSON inside <script type="application/json" id="dance-data"> (docs/view.md
// §Data): per dance its points (names, parents, End Site tips, limbs) and its positions quantised
// (quantised_positions.hpp), gzip-compressed and base64-encoded, which the page unpacks with
// DecompressionStream('gzip'); the song as a data: URL; the song's beats; the feedback.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dancepro/view/dance_points.hpp"
#include "dancepro/view/feedback.hpp"
#include "dancepro/view/page_song.hpp"

namespace dancepro::view {

// One dance as the data block carries it.
struct EncodedDance {
  std::string name;  // shown over the figure (the file's name)
  double frame_time = 1.0 / 60;
  int frames = 0;
  std::vector<std::string> points;
  std::vector<int> parents;
  std::vector<bool> tips;
  std::vector<int> limbs;  // per point (limbs.hpp), or empty where no skeleton map applies
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double scale = 1;
  // The box around every position of the dance, so that the page can lay the dances out
  // without a pass over all their frames.
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();
  std::string positions_base64;  // base64(gzip(pack_steps(quantised)))
  // Frame 0 dequantised (origin + scale · q, points × 3) as plain numbers: the page draws it
  // before it has unpacked the positions, so a figure is on the screen at once.
  std::vector<double> first_frame;

  double duration_s() const { return frames * frame_time; }
};

// Quantises, packs, compresses and encodes `points`. `limbs` is empty or one per point.
EncodedDance encode_dance(const std::string& name, const DancePoints& points, std::vector<int> limbs);

struct PageContent {
  std::vector<EncodedDance> dances;  // at least one
  std::optional<PageSong> song;
  std::vector<double> beats_s;       // the song's beats, seconds
  std::optional<double> tempo_bpm;
  std::optional<Feedback> feedback;
};

// The page runs to its longest dance.
double page_duration(const PageContent& content);

// The data block's JSON text, with every '<' written as \u003c so that no string in it can end
// the <script> element that holds it.
std::string page_data_json(const PageContent& content);

// The whole page.
std::string viewer_page(const PageContent& content);

}  // namespace dancepro::view
