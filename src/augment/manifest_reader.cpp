// manifest.json read back with every rule checked once (manifest_reader.hpp).
#include "dancepro/augment/manifest_reader.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

#include "dancepro/io/error.hpp"

namespace dancepro::augment {
namespace {

using nlohmann::json;

// The fields of one JSON object, each read with its type checked; errors name the file and
// `where` the object is ("manifest", "items[3] (name)").
class Fields {
 public:
  Fields(const json& object, std::string where, const std::string& file)
      : object_(object), where_(std::move(where)), file_(file) {}

  [[noreturn]] void fail(const std::string& message) const { throw Error(file_, where_ + ": " + message); }

  bool has(const char* key) const { return object_.contains(key) && !object_.at(key).is_null(); }

  const json& at(const char* key) const {
    const auto it = object_.find(key);
    if (it == object_.end()) fail(std::string("missing '") + key + "'");
    return *it;
  }

  std::string text(const char* key) const {
    const json& value = at(key);
    if (!value.is_string() || value.get_ref<const std::string&>().empty())
      fail(std::string("'") + key + "' must be a non-empty string");
    return value.get<std::string>();
  }

  // Absent or null: none (`augment` writes null for a dance without a song).
  std::optional<std::string> optional_text(const char* key) const {
    if (!has(key)) return std::nullopt;
    return text(key);
  }

  std::int64_t integer(const char* key, std::int64_t at_least, const char* rule) const {
    const json& value = at(key);
    if (!value.is_number_integer() || value.get<std::int64_t>() < at_least)
      fail(std::string("'") + key + "' must be " + rule);
    return value.get<std::int64_t>();
  }

  double positive(const char* key) const {
    const json& value = at(key);
    if (!value.is_number() || !(value.get<double>() > 0)) fail(std::string("'") + key + "' must be a positive number");
    return value.get<double>();
  }

  std::vector<int> integers(const char* key) const {
    return list<int>(at(key), key, "integers", [](const json& v) { return v.is_number_integer(); });
  }

  std::vector<double> numbers(const json& value, const std::string& name) const {
    return list<double>(value, name, "numbers", [](const json& v) { return v.is_number(); });
  }
  std::vector<double> numbers(const char* key) const { return numbers(at(key), key); }

  std::vector<std::vector<double>> rows(const char* key) const {
    const json& value = at(key);
    if (!value.is_array()) fail(std::string("'") + key + "' must be a list of lists of numbers");
    std::vector<std::vector<double>> out;
    for (std::size_t n = 0; n < value.size(); ++n) {
      out.push_back(numbers(value[n], std::string(key) + "[" + std::to_string(n) + "]"));
      if (out.back().size() != out.front().size())
        fail(std::string("'") + key + "' rows differ in length (" + std::to_string(out.front().size()) + " and " +
             std::to_string(out.back().size()) + ")");
    }
    return out;
  }

  Fields object(const char* key) const {
    const json& value = at(key);
    if (!value.is_object()) fail(std::string("'") + key + "' must be an object");
    return Fields(value, where_ + "." + key, file_);
  }

 private:
  // `value` as a list of T, each element passing `is` ("'NAME' must be a list of WHAT" otherwise).
  template <class T, class Is>
  std::vector<T> list(const json& value, const std::string& name, const char* what, Is is) const {
    const std::string rule = "'" + name + "' must be a list of " + what;
    if (!value.is_array()) fail(rule);
    std::vector<T> out;
    for (const json& v : value) {
      if (!is(v)) fail(rule);
      out.push_back(v.get<T>());
    }
    return out;
  }

  const json& object_;
  std::string where_;
  const std::string& file_;
};

ManifestEntry entry_of(const Fields& f) {
  // Read in the order of the fields' importance, so that a bare item names its first gap
  // ('bvh') rather than a detail.
  ManifestEntry e;
  e.name = f.text("name");
  e.bvh = f.text("bvh");
  e.professional = f.text("professional");
  e.professional_bvh = f.text("professional_bvh");
  e.gt_index = f.text("gt_index");
  e.frames = f.integer("frames", 3, "an integer ≥ 3");
  e.fps = f.positive("fps");
  e.copy = static_cast<int>(f.integer("k", 1, "an integer ≥ 1 (the copy's number)"));
  e.song = f.optional_text("song");
  e.song_file = f.optional_text("song_file");
  e.keypoints = f.integers("keypoints");
  e.keypoint_shifts = f.numbers("keypoint_shifts");
  e.keypoint_weights = f.rows("keypoint_weights");
  if (e.keypoint_shifts.size() != e.keypoints.size() || e.keypoint_weights.size() != e.keypoints.size())
    f.fail("keypoints, shifts and weights differ in count (" + std::to_string(e.keypoints.size()) + ", " +
           std::to_string(e.keypoint_shifts.size()) + ", " + std::to_string(e.keypoint_weights.size()) + ")");
  return e;
}

}  // namespace

ManifestFile read_manifest(const std::filesystem::path& file) {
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

  const Fields top(root, "manifest", source);
  ManifestFile manifest;
  manifest.file = file;
  manifest.schema = top.text("schema");
  if (manifest.schema != kManifestSchema)
    throw Error(source, "not an augment manifest: schema '" + manifest.schema + "', expected '" + kManifestSchema + "'");
  const json& version = top.at("version");
  if (!version.is_number_integer() || version.get<int>() != kManifestVersion)
    throw Error(source, "manifest version " + version.dump() + " is not supported (expected " +
                            std::to_string(kManifestVersion) + ")");
  manifest.version = version.get<int>();
  if (top.has("config")) manifest.config = top.text("config");

  const json& items = top.at("items");
  if (!items.is_array() || items.empty()) throw Error(source, "'items' must be a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::string where = "items[" + std::to_string(i) + "]";
    if (!items[i].is_object()) throw Error(source, where + " is not an object");
    if (items[i].contains("name") && items[i].at("name").is_string())
      where += " (" + items[i].at("name").get<std::string>() + ")";
    ManifestEntry entry = entry_of(Fields(items[i], where, source));
    if (!names.insert(entry.name).second) throw Error(source, where + ": duplicate name");
    manifest.items.push_back(std::move(entry));
  }

  const Fields weighted = top.object("weighted_joints");
  manifest.limb_joints = weighted.integers("limb");
  manifest.spine_joints = weighted.integers("spine");
  return manifest;
}

}  // namespace dancepro::augment
