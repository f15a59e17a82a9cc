#include "dancepro/eval/amateur_manifest.hpp"

#include "dancepro/augment/manifest_reader.hpp"

namespace dancepro::eval {

AmateurManifest read_amateur_manifest(const std::filesystem::path& file,
                                      const std::filesystem::path& amateur_dir) {
  // The rules (schema, version, fields) are augment's reader's, the same that the training sets
  // are read with; here the item paths are only resolved.
  const augment::ManifestFile read = augment::read_manifest(file);
  AmateurManifest manifest;
  manifest.file = file;
  manifest.schema = read.schema;
  manifest.version = read.version;
  const std::filesystem::path folder = file.parent_path();
  const std::filesystem::path bvh_folder = amateur_dir.empty() ? folder : amateur_dir;
  for (const augment::ManifestEntry& item : read.items) {
    AmateurDance dance;
    dance.name = item.name;
    dance.bvh = bvh_folder / item.bvh;
    dance.professional = item.professional;
    dance.professional_bvh = folder / item.professional_bvh;
    dance.gt_index = folder / item.gt_index;
    if (item.song_file) dance.song_file = folder / *item.song_file;
    dance.frames = item.frames;
    dance.fps = item.fps;
    manifest.dances.push_back(std::move(dance));
  }
  return manifest;
}

}  // namespace dancepro::eval
