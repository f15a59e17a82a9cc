// A set of amateur dances with their professional sources and ground-truth alignments, read into
// memory once as FK positions (hence PositionSet; the training data's set of directions is
// data::DanceSet): everything the set metrics need (set_metrics.hpp), so that several option sets
// can be evaluated without reading the files again.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dancepro/eval/amateur_manifest.hpp"
#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/skeleton.hpp"

namespace dancepro::eval {

// One dance as the metrics see it.
struct DancePositions {
  std::string name;
  std::filesystem::path bvh;
  motion::Skeleton skeleton;
  double fps = 60;
  std::int64_t frames = 0;
  motion::CanonicalJoints canonical{};  // the 21 canonical joints in `skeleton`
  // FK positions, frames × joints (skeleton.joint_count()), row-major, file units, global
  // (root trajectory included), from rotations normalised as motion::global_positions does.
  std::vector<Eigen::Vector3d> global;
};

// Root translation removed, root rotation kept: global[t, j] − global[t, root], the positions
// motion::root_relative_positions gives (p_0 = 0), up to round-off.
std::vector<Eigen::Vector3d> root_centred(const DancePositions& dance);

struct AmateurDanceData {
  DancePositions positions;
  std::vector<double> gt_index;  // amateur frame per music frame (one per frame)
  // For a dance that was aligned (enhance's output): per music frame, the amateur frame the
  // alignment shows (enhance --alignment-out), compared with gt_index for TimeError. Empty for
  // the untouched input, whose alignment is the identity.
  std::vector<double> alignment;
  std::size_t professional = 0;  // index into PositionSet::professionals
  std::vector<int> music_beats;  // beat frames of its song (empty unless loaded)
};

struct PositionSet {
  std::string joint_map;                    // name of the joint map that found the canonical joints
  std::vector<AmateurDanceData> amateurs;   // in manifest order
  std::vector<DancePositions> professionals;  // distinct, in order of first mention
  bool has_music_beats = false;             // AmateurDanceData::music_beats were loaded
};

struct PositionSetOptions {
  // A joint-map preset name ("aistpp", "cmu", …) or a YAML path (motion/joint_map.hpp); empty:
  // the first preset that fits the first dance.
  std::string joint_map;
  // Also decode each distinct song (the manifest's song_file) and track its beats, for the Beat
  // Align Score. Needs a build with an audio decoder (audio::have_decoder()).
  bool music_beats = false;
};

// Reads every amateur and professional BVH and gt_index of `manifest` (and songs, on request).
// Throws dancepro::Error naming the file on unreadable files, frame counts that disagree with the
// manifest, a skeleton the map does not fit, an amateur whose joints differ from its
// professional's, or a missing song_file when music beats are asked for.
PositionSet load_position_set(const AmateurManifest& manifest, const PositionSetOptions& options = {});

// The set with each amateur dance replaced by what `enhance` made of it: <pred_dir>/<name>.bvh
// (the same skeleton and frame count) and its alignment <pred_dir>/<name>.alignment.npy. Throws
// dancepro::Error naming the file for a missing or mismatched output.
PositionSet with_predictions(PositionSet set, const std::filesystem::path& pred_dir);

// DancePositions of a BVH already in memory (what `eval --model` evaluates without files).
DancePositions dance_positions(const std::string& name, const std::filesystem::path& source, const motion::BvhFile& bvh,
                               const motion::CanonicalJoints& canonical);

// The beat frames of a whole song as frames at `fps` frames per second, from the audio module's
// beat tracker with the `exact` preset (DESIGN §6.6, §6.7: 60 fps, hop = sample_rate / 60, so
// music frame t is motion frame t), rounded to the nearest frame at `fps` when it differs.
std::vector<int> song_beat_frames(const std::filesystem::path& song, double fps);

}  // namespace dancepro::eval
