#include "dancepro/data/dance_set.hpp"

#include <algorithm>

#include "dancepro/io/config.hpp"
#include "dancepro/io/error.hpp"


namespace dancepro::data {

int DanceSet::find_song(const std::string& song) const {
  const auto it = std::find_if(songs.begin(), songs.end(),
                               [&](const SongFeatures& s) { return s.song == song; });
  return it == songs.end() ? -1 : static_cast<int>(it - songs.begin());
}

int DanceSet::find_professional(const std::string& name) const {
  const auto it = std::find_if(professionals.begin(), professionals.end(),
                               [&](const ProfessionalDance& p) { return p.name == name; });
  return it == professionals.end() ? -1 : static_cast<int>(it - professionals.begin());
}

void append_set(DanceSet& into, DanceSet from) {
  if (io::dump_config(audio::feature_preset_schema(into.music_preset), false) !=
      io::dump_config(audio::feature_preset_schema(from.music_preset), false))
    throw Error("cannot merge dance sets made with different music presets ('" + into.music_preset.name +
                "' and '" + from.music_preset.name + "')");
  const int offset = static_cast<int>(into.professionals.size());
  for (auto& p : from.professionals) {
    if (into.find_professional(p.name) >= 0) throw Error("dance '" + p.name + "' is in both sets");
    into.professionals.push_back(std::move(p));
  }
  for (auto& s : from.songs)
    if (into.find_song(s.song) < 0) into.songs.push_back(std::move(s));
  for (auto& a : from.amateurs) {
    a.professional += offset;
    into.amateurs.push_back(std::move(a));
  }
}

}  // namespace dancepro::data
