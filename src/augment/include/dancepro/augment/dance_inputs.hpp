// Which professional dances an `augment` run reads, and which song belongs to each.
//
// Inputs that cannot be used are not errors: they are returned as skipped, with the reason, so
// that one bad file does not stop a 980-dance job.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dancepro::augment {

struct DanceInput {
  std::string name;                  // the dance (the BVH file's stem)
  std::filesystem::path bvh;         // the professional BVH
  std::string song;                  // the song's name (its file stem); empty if not resolved
  std::filesystem::path song_file;   // empty if songs are not resolved
  int split_index = 0;               // 0-based position in the list (the numpy seed rule)
};

struct SkippedInput {
  std::string name;    // a dance, or a dance copy "<name>_<k>"; bytes that are not UTF-8 as \xNN
  std::string reason;  // one line
};

struct DanceList {
  std::vector<DanceInput> dances;
  std::vector<SkippedInput> skipped;
};

struct InputSources {
  // Either a list of dance names (one per line; blank lines and '#' comments ignored) whose BVH
  // files are <bvh_dir>/<name>.bvh, or `input_dir`, every *.bvh in it in name order.
  std::filesystem::path split;
  std::filesystem::path bvh_dir;
  std::filesystem::path input_dir;
  // Songs. With `song_map` (lines "<dance name> <song file>", the file relative to `music_dir`,
  // or to the map's folder without one) a dance's song is the one named there; otherwise, with
  // `music_dir`, it is the AIST++ song id of the name (aistpp_song_id) as <music_dir>/<id>.mp3
  // (or .wav, .flac, .ogg). With neither, songs are not resolved. A dance whose song is unknown
  // or missing is skipped.
  std::filesystem::path music_dir;
  std::filesystem::path song_map;
};

// Throws dancepro::Error only when a list, folder or map itself cannot be read, or the sources
// are contradictory (both or neither of split/input_dir). A dance whose name, BVH path or song
// path is not valid UTF-8 is skipped (the manifest is JSON and could not name it).
DanceList list_dances(const InputSources& sources);

// The song id inside an AIST++ dance name: the second-to-last '_'-separated field
// ("gBR_sBM_cAll_d04_mBR0_ch01" → "mBR0"), as the authors take it; empty for names with fewer
// than two fields.
std::string aistpp_song_id(std::string_view dance_name);

}  // namespace dancepro::augment
