// `eval --model DIR`: the pipeline over every amateur dance of a manifest, in memory — each dance
// enhanced with its song, the result and its alignment put where the dance was, ready for
// eval::evaluate_set (the same numbers as `enhance` into a folder, then `eval --pred`).
#pragma once

#include "dancepro/eval/amateur_manifest.hpp"
#include "dancepro/eval/position_set.hpp"
#include "dancepro/pipeline/enhance.hpp"

namespace dancepro::pipeline {

// `input`: load_position_set(manifest) (the amateurs in manifest order). Runs `jobs` dances at a
// time. Throws dancepro::Error for an item without a song_file, or the first dance that fails.
eval::PositionSet enhance_set(const Enhancer& enhancer, const eval::AmateurManifest& manifest, eval::PositionSet input,
                           const EnhanceOptions& options, int jobs);

}  // namespace dancepro::pipeline
