// Input lists: split files, BVH folders, song maps; unusable inputs become skipped entries.
#include "dancepro/augment/dance_inputs.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "dancepro/io/error.hpp"
#include "dancepro/io/utf8.hpp"

namespace dancepro::augment {
namespace {

namespace fs = std::filesystem;

// Non-blank lines with '#' comments and surrounding white space removed, with their line numbers.
std::vector<std::pair<long, std::string>> content_lines(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string(), "cannot open");
  std::vector<std::pair<long, std::string>> lines;
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const auto last = line.find_last_not_of(" \t\r");
    lines.emplace_back(number, line.substr(first, last - first + 1));
  }
  return lines;
}

std::map<std::string, fs::path> read_song_map(const fs::path& map, const fs::path& music_dir) {
  const fs::path base = music_dir.empty() ? map.parent_path() : music_dir;
  std::map<std::string, fs::path> songs;
  for (const auto& [number, line] : content_lines(map)) {
    std::istringstream fields(line);
    std::string dance, song, extra;
    if (!(fields >> dance >> song) || (fields >> extra))
      throw Error(map.string(), number, "expected '<dance name> <song file>'");
    if (!songs.emplace(dance, base / song).second)
      throw Error(map.string(), number, "dance '" + dance + "' is mapped twice");
  }
  return songs;
}

fs::path find_song(const fs::path& music_dir, const std::string& id) {
  for (const char* ext : {".mp3", ".wav", ".flac", ".ogg"})
    if (const fs::path p = music_dir / (id + ext); fs::is_regular_file(p)) return p;
  return {};
}

// Resolves the song of `dance`; returns the reason it cannot, or an empty string.
std::string resolve_song(DanceInput& dance, const InputSources& sources,
                         const std::map<std::string, fs::path>& song_map) {
  if (!sources.song_map.empty()) {
    const auto it = song_map.find(dance.name);
    if (it == song_map.end()) return "no song for it in " + sources.song_map.string();
    if (!fs::is_regular_file(it->second)) return "song file missing: " + it->second.string();
    dance.song_file = it->second;
  } else if (!sources.music_dir.empty()) {
    const std::string id = aistpp_song_id(dance.name);
    if (id.empty()) return "not an AIST++ name, so its song is unknown (give a song map)";
    dance.song_file = find_song(sources.music_dir, id);
    if (dance.song_file.empty())
      return "song '" + id + "' missing in " + sources.music_dir.string();
  } else {
    return {};
  }
  dance.song = dance.song_file.stem().string();
  return {};
}

std::string non_utf8_reason(const DanceInput& dance) {
  const char* what = !io::is_valid_utf8(dance.name)                ? "its name"
                     : !io::is_valid_utf8(dance.bvh.string())       ? "its BVH path"
                     : !io::is_valid_utf8(dance.song_file.string()) ? "its song's path"
                                                                    : nullptr;
  if (!what) return {};
  return std::string(what) + " is not valid UTF-8, which manifest.json (JSON) cannot hold; rename it";
}

}  // namespace

std::string aistpp_song_id(std::string_view name) {
  const auto last = name.rfind('_');
  if (last == std::string_view::npos || last == 0) return {};
  const auto before = name.rfind('_', last - 1);
  const auto start = before == std::string_view::npos ? 0 : before + 1;
  return std::string(name.substr(start, last - start));
}

DanceList list_dances(const InputSources& sources) {
  if (sources.split.empty() == sources.input_dir.empty())
    throw Error("give either a split list or an input folder of BVH files");
  std::vector<std::pair<std::string, fs::path>> named;  // (name, bvh)
  if (!sources.split.empty()) {
    if (sources.bvh_dir.empty()) throw Error("a split list needs the folder of its BVH files");
    for (const auto& [number, line] : content_lines(sources.split))
      named.emplace_back(line, sources.bvh_dir / (line + ".bvh"));
  } else {
    if (!fs::is_directory(sources.input_dir))
      throw Error(sources.input_dir.string(), "not a folder");
    for (const auto& entry : fs::directory_iterator(sources.input_dir))
      if (entry.is_regular_file() && entry.path().extension() == ".bvh")
        named.emplace_back(entry.path().stem().string(), entry.path());
    std::sort(named.begin(), named.end());
  }
  const auto song_map = sources.song_map.empty()
                            ? std::map<std::string, fs::path>{}
                            : read_song_map(sources.song_map, sources.music_dir);

  DanceList list;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < named.size(); ++i) {
    DanceInput dance;
    dance.name = named[i].first;
    dance.bvh = named[i].second;
    dance.split_index = static_cast<int>(i);
    std::string reason;
    if (!seen.insert(dance.name).second) reason = "listed more than once";
    else if (!fs::is_regular_file(dance.bvh)) reason = "no BVH file at " + io::printable(dance.bvh.string());
    else reason = resolve_song(dance, sources, song_map);
    // The manifest is JSON, which holds only UTF-8 text: a name or path in another encoding
    // (caf\xe9.bvh, Latin-1) could not be written into it, so the dance is skipped, its name
    // shown with \xNN escapes.
    if (reason.empty()) reason = non_utf8_reason(dance);
    if (reason.empty()) list.dances.push_back(std::move(dance));
    else list.skipped.push_back({io::escape_invalid_utf8(dance.name), reason});
  }
  return list;
}

}  // namespace dancepro::augment
