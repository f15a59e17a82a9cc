#include "dancepro/eval/position_set.hpp"

#include <cmath>
#include <map>
#include <optional>

#include "dancepro/audio/decode.hpp"
#include "dancepro/audio/feature_preset.hpp"
#include "dancepro/audio/music_features.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/joint_map.hpp"
#include "dancepro/motion/motion.hpp"

namespace dancepro::eval {
namespace {

motion::JointMap choose_joint_map(const std::string& joint_map, const DancePositions& first) {
  if (!joint_map.empty()) return motion::load_joint_map(joint_map);
  std::optional<motion::JointMap> detected = motion::detect_joint_map(first.skeleton);
  if (!detected) throw Error(first.bvh.string(), "no joint map preset fits this skeleton; name a map");
  return *detected;
}

DancePositions read_positions(const std::string& name, const std::filesystem::path& bvh) {
  return dance_positions(name, bvh, motion::read_bvh(bvh), {});
}

void require_frames(const DancePositions& dance, const AmateurDance& item) {
  if (dance.frames != item.frames)
    throw Error(dance.bvh.string(), std::to_string(dance.frames) + " frames, but the manifest gives " +
                                        std::to_string(item.frames) + " for " + item.name);
}

}  // namespace

DancePositions dance_positions(const std::string& name, const std::filesystem::path& source, const motion::BvhFile& bvh,
                               const motion::CanonicalJoints& canonical) {
  const motion::Motion m = motion::motion_from_bvh(bvh);
  DancePositions dance;
  dance.name = name;
  dance.bvh = source;
  dance.skeleton = m.skeleton;
  dance.fps = m.fps;
  dance.frames = m.frames;
  dance.canonical = canonical;
  dance.global = motion::global_positions(m);
  return dance;
}

PositionSet with_predictions(PositionSet set, const std::filesystem::path& pred_dir) {
  for (AmateurDanceData& amateur : set.amateurs) {
    const std::string& name = amateur.positions.name;
    const std::filesystem::path bvh = pred_dir / (name + ".bvh");
    const std::filesystem::path alignment = pred_dir / (name + ".alignment.npy");
    if (!std::filesystem::is_regular_file(bvh)) throw Error(bvh.string(), "no enhanced dance for " + name + " (enhance --out " + pred_dir.string() + ")");
    DancePositions predicted = read_positions(name, bvh);
    if (predicted.skeleton.names != amateur.positions.skeleton.names)
      throw Error(bvh.string(), "joints differ from those of the amateur dance it was made from");
    if (predicted.frames != amateur.positions.frames)
      throw Error(bvh.string(), std::to_string(predicted.frames) + " frames, but " + name + " has " +
                                    std::to_string(amateur.positions.frames));
    predicted.canonical = amateur.positions.canonical;
    amateur.alignment = io::read_npy(alignment).to<double>();
    if (amateur.alignment.size() != amateur.gt_index.size())
      throw Error(alignment.string(), std::to_string(amateur.alignment.size()) + " frames, but " + name + " has " +
                                          std::to_string(amateur.gt_index.size()));
    amateur.positions = std::move(predicted);
  }
  return set;
}

std::vector<Eigen::Vector3d> root_centred(const DancePositions& dance) {
  const auto joints = static_cast<std::size_t>(dance.skeleton.joint_count());
  std::vector<Eigen::Vector3d> positions(dance.global.size());
  for (std::size_t t = 0; t * joints < dance.global.size(); ++t)
    for (std::size_t j = 0; j < joints; ++j)
      positions[t * joints + j] = dance.global[t * joints + j] - dance.global[t * joints];
  return positions;
}

std::vector<int> song_beat_frames(const std::filesystem::path& song, double fps) {
  if (!(fps > 0)) throw Error(song.string(), "music beats need a positive frame rate");
  const audio::FeaturePreset preset = audio::exact_preset();
  const audio::Audio samples = audio::to_preset_rate(audio::decode_audio(song, {.quiet = true}), preset);
  const audio::BeatTrack beats =
      audio::preset_beats(audio::preset_onset(audio::preset_db(audio::preset_mel(samples, preset), preset), preset), preset);
  // The preset's frames are at exactly preset.fps (60); a BVH's "Frame Time: 0.016667" says
  // 59.9988, whose hop would not be a whole number of samples. Beat times map to the nearest
  // dance frame, which for these rates is the same frame.
  std::vector<int> frames;
  for (const std::int64_t b : beats.beat_frames)
    frames.push_back(static_cast<int>(std::lround(static_cast<double>(b) * fps / preset.fps)));
  return frames;
}

PositionSet load_position_set(const AmateurManifest& manifest, const PositionSetOptions& options) {
  if (manifest.dances.empty()) throw Error(manifest.file.string(), "no dances");
  const std::string& joint_map = options.joint_map;
  PositionSet set;
  set.has_music_beats = options.music_beats;
  std::map<std::filesystem::path, std::vector<int>> song_beats;
  std::optional<motion::JointMap> map;
  std::map<std::filesystem::path, std::size_t> professional_index;
  for (const AmateurDance& item : manifest.dances) {
    AmateurDanceData amateur;
    amateur.positions = read_positions(item.name, item.bvh);
    require_frames(amateur.positions, item);
    if (!map) map = choose_joint_map(joint_map, amateur.positions);
    amateur.positions.canonical = motion::resolve_canonical_joints(*map, amateur.positions.skeleton, item.bvh.string());

    const auto [it, inserted] = professional_index.try_emplace(item.professional_bvh, set.professionals.size());
    if (inserted) {
      DancePositions professional = read_positions(item.professional, item.professional_bvh);
      professional.canonical =
          motion::resolve_canonical_joints(*map, professional.skeleton, item.professional_bvh.string());
      set.professionals.push_back(std::move(professional));
    }
    amateur.professional = it->second;
    const DancePositions& professional = set.professionals[amateur.professional];
    if (amateur.positions.skeleton.names != professional.skeleton.names)
      throw Error(item.bvh.string(), "joints differ from those of its professional " + item.professional);
    require_frames(professional, item);

    amateur.gt_index = io::read_npy(item.gt_index).to<double>();
    if (static_cast<std::int64_t>(amateur.gt_index.size()) != item.frames)
      throw Error(item.gt_index.string(), std::to_string(amateur.gt_index.size()) +
                                              " music frames, but the dance has " + std::to_string(item.frames));
    if (options.music_beats) {
      if (item.song_file.empty()) throw Error(manifest.file.string(), item.name + ": no song_file for the music beats");
      auto song = song_beats.find(item.song_file);
      if (song == song_beats.end())
        song = song_beats.emplace(item.song_file, song_beat_frames(item.song_file, item.fps)).first;
      amateur.music_beats = song->second;
    }
    set.amateurs.push_back(std::move(amateur));
  }
  set.joint_map = map->name;
  return set;
}

}  // namespace dancepro::eval
