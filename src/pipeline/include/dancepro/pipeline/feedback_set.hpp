// `eval --feedback DIR`: the feedback of every dance of an amateur set as enhance made it (eval
// --pred DIR or --model DIR): DIR/NAME.feedback.json per dance (feedback_json.hpp) and
// DIR/feedback_set.json, the set's summary (docs/feedback.md §A set).
//
// Each dance's feedback is computed as enhance computes it, from what the set holds: the input's
// and the output's FK positions, the output's alignment (per output frame, the input frame it
// shows: matched_from_alignment), and the song's beats (eval::PositionSet::music_beats).
#pragma once

#include <filesystem>
#include <span>
#include <vector>

#include "dancepro/eval/amateur_manifest.hpp"
#include "dancepro/eval/position_set.hpp"
#include "dancepro/pipeline/feedback.hpp"

namespace dancepro::pipeline {

// `input`: the untouched set (load_position_set with music beats); `enhanced`: the same dances as
// enhance made them (with_predictions or enhance_set). `path_timing`: false where the alignment is
// the identity (--mode spatial). Throws dancepro::Error for a set without music beats or sets that
// do not match.
std::vector<DanceFeedback> set_feedback(const eval::PositionSet& input, const eval::PositionSet& enhanced,
                                        bool path_timing = true);

// The summary file's JSON: the beats of every dance pooled, per limb the extents of every
// interval of every dance pooled, and one line per dance.
std::string feedback_set_json(const eval::AmateurManifest& manifest, std::span<const DanceFeedback> feedback);

// Writes the per-dance files and the summary into `folder` (created), each atomically. Throws
// dancepro::Error for a folder that cannot be made (a file in the way).
void write_set_feedback(const std::filesystem::path& folder, const eval::AmateurManifest& manifest,
                        std::span<const DanceFeedback> feedback);

}  // namespace dancepro::pipeline
