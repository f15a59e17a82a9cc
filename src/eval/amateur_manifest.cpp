#include "dancepro/eval/amateur_manifest.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

using nlohmann::json;

constexpr int kSupportedVersion = 1;

const json& field(const json& object, const char* key, const std::string& where, const std::string& file) {
  const auto it = object.find(key);
  if (it == object.end()) throw Error(file, where + ": missing '" + key + "'");
  return *it;
}

std::string string_field(const json& object, const char* key, const std::string& where, const std::string& file) {
  const json& value = field(object, key, where, file);
  if (!value.is_string() || value.get_ref<const std::string&>().empty())
    throw Error(file, where + ": '" + key + "' must be a non-empty string");
  return value.get<std::string>();
}

}  // namespace

AmateurManifest read_amateur_manifest(const std::filesystem::path& file,
                                      const std::filesystem::path& amateur_dir) {
  const std::string source = file.string();
  std::ifstream in(file);
  if (!in) throw Error(source, "cannot open the manifest");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::parse_error& e) {
    throw Error(source, std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object()) throw Error(source, "the manifest is not a JSON object");

  AmateurManifest manifest;
  manifest.file = file;
  // A named string, not a literal: GCC 13 takes a temporary argument of a function that returns
  // a reference for a dangling one (-Wdangling-reference).
  const std::string top = "manifest";
  manifest.schema = string_field(root, "schema", top, source);
  const json& version = field(root, "version", top, source);
  if (!version.is_number_integer() || version.get<int>() != kSupportedVersion)
    throw Error(source, "manifest version " + version.dump() + " is not supported (expected " +
                            std::to_string(kSupportedVersion) + ")");
  manifest.version = version.get<int>();

  const json& items = field(root, "items", top, source);
  if (!items.is_array() || items.empty()) throw Error(source, "'items' must be a non-empty list");
  const std::filesystem::path folder = file.parent_path();
  const std::filesystem::path bvh_folder = amateur_dir.empty() ? folder : amateur_dir;
  std::set<std::string> names;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const json& item = items[i];
    std::string where = "items[" + std::to_string(i) + "]";
    if (!item.is_object()) throw Error(source, where + " is not an object");
    AmateurDance dance;
    dance.name = string_field(item, "name", where, source);
    where += " (" + dance.name + ")";
    if (!names.insert(dance.name).second) throw Error(source, where + ": duplicate name");
    dance.bvh = bvh_folder / string_field(item, "bvh", where, source);
    dance.professional = string_field(item, "professional", where, source);
    dance.professional_bvh = folder / string_field(item, "professional_bvh", where, source);
    dance.gt_index = folder / string_field(item, "gt_index", where, source);
    // `augment` writes null for a dance without a song.
    if (item.contains("song_file") && !item["song_file"].is_null())
      dance.song_file = folder / string_field(item, "song_file", where, source);
    const json& frames = field(item, "frames", where, source);
    if (!frames.is_number_integer() || frames.get<std::int64_t>() < 3)
      throw Error(source, where + ": 'frames' must be an integer ≥ 3");
    dance.frames = frames.get<std::int64_t>();
    const json& fps = field(item, "fps", where, source);
    if (!fps.is_number() || !(fps.get<double>() > 0)) throw Error(source, where + ": 'fps' must be a positive number");
    dance.fps = fps.get<double>();
    manifest.dances.push_back(std::move(dance));
  }
  return manifest;
}

}  // namespace dancepro::eval
