#include "dancepro/data/training_set.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <map>
#include <numeric>

#include "dancepro/data/amateur_resynthesis.hpp"
#include "dancepro/data/song_features.hpp"
#include "dancepro/data/network_inputs.hpp"
#include "dancepro/io/error.hpp"
#include "parallel_for.hpp"

namespace dancepro::data {

void make_missing_amateurs(DanceSet& set, int threads) {
  parallel_for(static_cast<int>(set.amateurs.size()), threads, [&](int i) {
    AmateurCopy& a = set.amateurs[i];
    if (a.directions.empty() && a.recipe)
      resynthesise_amateur(set.professionals.at(a.professional), *a.recipe, a);
  });
}

int TrainingSet::frames(int example) const {
  return dances.professionals[dances.amateurs[example].professional].frames;
}

TrainingSet prepare_training_set(DanceSet dances, int threads) {
  TrainingSet set;
  set.dances = std::move(dances);
  DanceSet& d = set.dances;
  const int copies = static_cast<int>(d.amateurs.size());
  const int pros = static_cast<int>(d.professionals.size());
  for (const auto& p : d.professionals)
    if (d.find_song(p.song) < 0) throw Error("dance '" + p.name + "': its song '" + p.song + "' is not in the set");
  set.music.resize(pros);
  set.motion_features.resize(copies);
  set.gt_alignment.resize(copies);
  parallel_for(pros, threads, [&](int i) {
    const ProfessionalDance& p = d.professionals[i];
    set.music[i] = dance_music_features(d.songs[d.find_song(p.song)], p.frames, d.music_preset);
  });
  parallel_for(copies, threads, [&](int i) {
    AmateurCopy& a = d.amateurs[i];
    if (a.professional < 0 || a.professional >= pros) throw Error("copy '" + a.name + "' has no professional dance");
    const ProfessionalDance& p = d.professionals[a.professional];
    if (a.directions.empty() && a.recipe) resynthesise_amateur(p, *a.recipe, a);
    const auto frames = static_cast<std::size_t>(p.frames);
    if (a.directions.size() != frames * kDirectionChannels || a.root_positions.size() != frames * 3 ||
        a.gt_index.size() != frames)
      throw Error("copy '" + a.name + "' does not have the " + std::to_string(frames) + " frames of its professional");
    set.motion_features[i] = motion_features(a.directions, a.root_positions, p.bone_lengths);
    set.gt_alignment[i] = gt_alignment(a.gt_index);
  });
  return set;
}

DanceSet select_subset(DanceSet set, int max_dances, int max_copies) {
  const int n = static_cast<int>(set.professionals.size());
  std::vector<int> keep;  // old professional indices, in order
  if (max_dances <= 0 || max_dances >= n) {
    for (int i = 0; i < n; ++i) keep.push_back(i);
  } else {
    for (int k = 0; k < max_dances; ++k) keep.push_back(static_cast<int>(static_cast<long>(k) * n / max_dances));
  }
  std::map<int, int> renumber;
  DanceSet out;
  out.music_preset = set.music_preset;
  for (const int i : keep) {
    renumber[i] = static_cast<int>(out.professionals.size());
    out.professionals.push_back(std::move(set.professionals[i]));
  }
  std::vector<AmateurCopy> copies;
  for (auto& a : set.amateurs)
    if (renumber.count(a.professional)) copies.push_back(std::move(a));
  std::stable_sort(copies.begin(), copies.end(), [](const AmateurCopy& x, const AmateurCopy& y) { return x.copy < y.copy; });
  std::map<int, int> taken;
  for (auto& a : copies) {
    if (max_copies > 0 && taken[a.professional] >= max_copies) continue;
    ++taken[a.professional];
    a.professional = renumber[a.professional];
    out.amateurs.push_back(std::move(a));
  }
  std::stable_sort(out.amateurs.begin(), out.amateurs.end(), [](const AmateurCopy& x, const AmateurCopy& y) {
    return x.professional != y.professional ? x.professional < y.professional : x.copy < y.copy;
  });
  for (auto& s : set.songs) {
    const bool used = std::any_of(out.professionals.begin(), out.professionals.end(), [&](const ProfessionalDance& p) { return p.song == s.song; });
    if (used) out.songs.push_back(std::move(s));
  }
  return out;
}

void add_professional_copies(DanceSet& set) {
  for (const AmateurCopy& a : set.amateurs)
    if (a.copy == 0) throw Error("professional copies: the set already holds " + a.name);
  for (int p = 0; p < static_cast<int>(set.professionals.size()); ++p) {
    const ProfessionalDance& pro = set.professionals[p];
    AmateurCopy copy;
    copy.name = pro.name + "_0";
    copy.professional = p;
    copy.copy = 0;
    copy.gt_index.resize(static_cast<std::size_t>(pro.frames));
    std::iota(copy.gt_index.begin(), copy.gt_index.end(), 0.0);
    copy.directions = pro.directions;
    copy.root_positions = pro.root_positions;
    set.amateurs.push_back(std::move(copy));
  }
}

}  // namespace dancepro::data
