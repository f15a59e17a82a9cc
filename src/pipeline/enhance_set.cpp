#include "dancepro/pipeline/enhance_set.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "dancepro/io/error.hpp"
#include "dancepro/io/progress.hpp"

namespace dancepro::pipeline {

eval::PositionSet enhance_set(const Enhancer& enhancer, const eval::AmateurManifest& manifest, eval::PositionSet input,
                           const EnhanceOptions& options, int jobs) {
  if (input.amateurs.size() != manifest.dances.size()) throw Error(manifest.file.string(), "the set is not this manifest's");
  for (const eval::AmateurDance& item : manifest.dances)
    if (item.song_file.empty()) throw Error(manifest.file.string(), item.name + ": no song_file to enhance it with");
  io::Progress bar("enhance", static_cast<std::int64_t>(input.amateurs.size()), "dances");
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  std::exception_ptr failure;
  const auto work = [&] {
    for (std::size_t i; (i = next++) < manifest.dances.size();) {
      try {
        const eval::AmateurDance& item = manifest.dances[i];
        eval::AmateurDanceData& amateur = input.amateurs[i];
        const EnhanceResult result = enhancer.enhance_files(item.bvh, item.song_file, options);
        eval::DancePositions positions = eval::dance_positions(item.name, item.bvh, result.bvh, amateur.positions.canonical);
        amateur.positions = std::move(positions);
        amateur.alignment = result.alignment;
      } catch (...) {
        const std::lock_guard guard(lock);
        if (!failure) failure = std::current_exception();
        next = manifest.dances.size();
      }
      const std::lock_guard guard(lock);
      bar.advance();
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < std::max(1, jobs); ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  bar.finish();
  if (failure) std::rethrow_exception(failure);
  return input;
}

}  // namespace dancepro::pipeline
