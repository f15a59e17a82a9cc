// make-cache: a training cache from an `augment` output folder (DESIGN §3.2, data/cache.hpp) —
// the professional dances, their songs' features and the amateur copies (as directions or as
// recipes), in one safetensors file small enough to carry to the GPU machine.
//   make-cache --manifest build/amateur_train/manifest.json --store recipes
//              --out .device/cache/train.safetensors
//   make-cache --manifest ../shared/data/amateur_val/manifest.json --amateur-dir build/data/amateur_val
//              --store directions --bits 16 --out .device/cache/val.safetensors
//   make-cache --info .device/cache/train.safetensors
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

#include "dancepro/audio/feature_preset.hpp"
#include "dancepro/data/augment_output.hpp"
#include "dancepro/data/cache.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/tool.hpp"

namespace {

void print_summary(const std::filesystem::path& path) {
  const auto s = dancepro::data::summarise_cache(path);
  std::printf("%s: %.1f MiB\n  %d professional dances (%lld frames), %d songs, %d amateur copies (%lld frames)\n"
              "  directions %d-bit octahedral, music preset %s\n  %s\n",
              path.c_str(), static_cast<double>(std::filesystem::file_size(path)) / (1024.0 * 1024.0),
              s.professionals, static_cast<long long>(s.professional_frames), s.songs, s.amateurs,
              static_cast<long long>(s.amateur_frames), s.direction_bits, s.music_preset.c_str(),
              s.description.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dancepro;
  CLI::App app{"Make a training cache (one safetensors file) from an augment output folder: professional "
               "directions (octahedral), root tracks, song features (uint8) and the amateur copies as "
               "directions or as their recipes (made again when training starts)."};
  data::AugmentOutputSource source;
  std::vector<std::filesystem::path> manifests;
  std::filesystem::path out, info;
  std::string store = "recipes", preset_name = "exact";
  data::CacheOptions options;
  app.add_option("--manifest", manifests,
                 "manifest.json of an augment output (or of amateur_val); several are merged into one cache");
  app.add_option("--professional-dir", source.professional_dir, "folder of <professional>.bvh (default: the manifest's paths)");
  app.add_option("--music-dir", source.music_dir, "folder of <song id>.mp3 (default: the manifest's paths)");
  app.add_option("--amateur-dir", source.amateur_dir, "folder of the copies' BVH files (default: the manifest's folder)");
  app.add_option("--joint-map", source.joint_map, "skeleton joint map preset or file");
  app.add_option("--store", store, "how amateur copies are stored")->check(CLI::IsMember({"recipes", "directions"}));
  app.add_option("--bits", options.direction_bits, "octahedral bits per axis (8: int8, 9-16: int16)")->check(CLI::Range(4, 16));
  app.add_option("--preset", preset_name, "music feature preset: exact, official or a YAML file");
  app.add_option("--description", options.description, "free text kept in the cache");
  // A plain range: CLI::NonNegativeNumber's message printed DBL_MAX (309 digits).
  app.add_option("--threads", source.threads, "worker threads (0: all cores)")->check(CLI::Range(0, 4096));
  app.add_option("--out", out, "the cache file to write");
  app.add_option("--info", info, "print what a cache holds and exit")->check(CLI::ExistingFile);
  return io::run_tool(app, argc, argv, [&] {
    if (!info.empty()) {
      print_summary(info);
      return 0;
    }
    if (manifests.empty() || out.empty()) throw Error("--manifest and --out are required (or --info FILE)");
    options.amateurs = store == "recipes" ? data::AmateurStorage::Recipes : data::AmateurStorage::Directions;
    source.read_amateur_bvh = options.amateurs == data::AmateurStorage::Directions;
    const audio::FeaturePreset preset = audio::load_feature_preset(preset_name);
    data::DanceSet set;
    set.music_preset = preset;
    std::string sources;
    for (const auto& manifest : manifests) {
      source.manifest = manifest;
      data::append_set(set, data::read_augment_output(source, preset));
      sources += (sources.empty() ? "" : ", ") + manifest.string();
    }
    if (options.description.empty()) options.description = "made by make-cache from " + sources;
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    data::write_cache(out, set, options);
    print_summary(out);
    return 0;
  });
}
