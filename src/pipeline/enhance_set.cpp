#include "dancepro/pipeline/enhance_set.hpp"

#include <mutex>

#include "dancepro/io/error.hpp"
#include "dancepro/io/parallel_for.hpp"
#include "dancepro/io/progress.hpp"

namespace dancepro::pipeline {

eval::PositionSet enhance_set(const Enhancer& enhancer, const eval::AmateurManifest& manifest, eval::PositionSet input,
                           const EnhanceOptions& options, int jobs) {
  if (input.amateurs.size() != manifest.dances.size()) throw Error(manifest.file.string(), "the set is not this manifest's");
  for (const eval::AmateurDance& item : manifest.dances)
    if (item.song_file.empty()) throw Error(manifest.file.string(), item.name + ": no song_file to enhance it with");
  io::Progress bar("enhance", static_cast<std::int64_t>(input.amateurs.size()), "dances");
  std::mutex lock;
  io::parallel_for(manifest.dances.size(), jobs, [&](std::size_t i) {
    const eval::AmateurDance& item = manifest.dances[i];
    eval::AmateurDanceData& amateur = input.amateurs[i];
    const EnhanceResult result = enhancer.enhance_files(item.bvh, item.song_file, options);
    amateur.positions = eval::dance_positions(item.name, item.bvh, result.bvh, amateur.positions.canonical);
    amateur.alignment = result.alignment;
    const std::lock_guard guard(lock);
    bar.advance();
  });
  bar.finish();
  return input;
}

}  // namespace dancepro::pipeline
