// Temporal disturbance: shift draws with either check, the warp, and frame sampling.
#include "dancepro/augment/temporal_disturbance.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::augment {
namespace {

bool strictly_increasing(std::span<const double> x) {
  return std::adjacent_find(x.begin(), x.end(), [](double a, double b) { return b <= a; }) ==
         x.end();
}

bool acceptable(std::vector<double>& knots, int frames, Quirks quirks) {
  if (quirks == Quirks::Dancepro) return strictly_increasing(knots);
  std::sort(knots.begin(), knots.end());
  return strictly_increasing(knots) && knots.front() >= 0 && knots.back() < frames;
}

void check_keys(std::span<const int> key_frames, std::span<const double> knots, int frames) {
  if (key_frames.size() < 2 || knots.size() != key_frames.size() || key_frames.front() != 0 ||
      key_frames.back() != frames - 1)
    throw Error("temporal warp: key frames must run from 0 to frames - 1, one knot each");
}

}  // namespace

ShiftedKeys draw_shifts(UniformStream& stream, std::span<const int> key_frames, int frames,
                        const TemporalSettings& settings, Quirks quirks) {
  ShiftedKeys out;
  out.knots.assign(key_frames.begin(), key_frames.end());
  if (!settings.enabled) return out;
  std::vector<double> candidate;
  while (out.draws < settings.max_draws) {
    ++out.draws;
    candidate.assign(key_frames.begin(), key_frames.end());
    for (std::size_t n = 1; n + 1 < candidate.size(); ++n)
      candidate[n] += stream.tanh_draw(settings.alpha, settings.beta);
    if (acceptable(candidate, frames, quirks)) {
      out.knots = std::move(candidate);
      return out;
    }
  }
  throw Error("no key-point shifts that keep the " + std::to_string(key_frames.size()) +
              " key points of " + std::to_string(frames) + " frames in order in " +
              std::to_string(settings.max_draws) + " draws");
}

std::vector<double> warp_sources(std::span<const int> key_frames, std::span<const double> knots,
                                 int frames, Quirks quirks) {
  check_keys(key_frames, knots, frames);
  const int last_segment = static_cast<int>(key_frames.size()) - 2;
  std::vector<double> s(static_cast<std::size_t>(frames));
  int n = 0;  // segment [k_n, k_{n+1}] holding t
  for (int t = 0; t < frames; ++t) {
    // Dancepro: k_n <= t < k_{n+1}, so t = k_n gives k'_n exactly. Authors (scipy's
    // searchsorted(side='left') clipped to [1, K−1]): k_n < t <= k_{n+1}.
    if (quirks == Quirks::Dancepro)
      while (n < last_segment && t >= key_frames[n + 1]) ++n;
    else
      while (n < last_segment && t > key_frames[n + 1]) ++n;
    const double slope = (knots[n + 1] - knots[n]) / (key_frames[n + 1] - key_frames[n]);
    s[t] = std::clamp(slope * (t - key_frames[n]) + knots[n], 0.0, frames - 1.0);
  }
  if (quirks == Quirks::Dancepro) s.back() = frames - 1;
  return s;
}

motion::Motion sample_frames(const motion::Motion& motion, std::span<const double> sources,
                             RotationBlend blend) {
  const int joints = motion.joint_count();
  motion::Motion out;
  out.skeleton = motion.skeleton;
  out.fps = motion.fps;
  out.frames = static_cast<int>(sources.size());
  out.rotations.resize(static_cast<std::size_t>(out.frames) * joints);
  out.root_positions.resize(static_cast<std::size_t>(out.frames));
  for (int t = 0; t < out.frames; ++t) {
    const double s = sources[t];
    if (!(s >= 0 && s <= motion.frames - 1))
      throw Error("sample_frames: source frame " + std::to_string(s) + " outside 0.." +
                  std::to_string(motion.frames - 1));
    const int a = static_cast<int>(std::floor(s)), b = static_cast<int>(std::ceil(s));
    if (a == b) {
      for (int j = 0; j < joints; ++j) out.rotation(t, j) = motion.rotation(a, j);
      out.root_positions[t] = motion.root_positions[a];
      continue;
    }
    const double wa = b - s, wb = s - a;  // the authors' weights (upper − s, s − lower)
    for (int j = 0; j < joints; ++j) {
      const Eigen::Quaterniond& qa = motion.rotation(a, j);
      const Eigen::Quaterniond& qb = motion.rotation(b, j);
      out.rotation(t, j) = blend == RotationBlend::Slerp
                               ? qa.slerp(wb, qb)
                               : Eigen::Quaterniond(qa.coeffs() * wa + qb.coeffs() * wb);
    }
    out.root_positions[t] = motion.root_positions[a] * wa + motion.root_positions[b] * wb;
  }
  return out;
}

int count_hemisphere_flips(const motion::Motion& motion, std::span<const double> sources) {
  int flips = 0;
  for (const double s : sources) {
    const int a = static_cast<int>(std::floor(s)), b = static_cast<int>(std::ceil(s));
    if (a == b) continue;
    for (int j = 0; j < motion.joint_count(); ++j)
      if (motion.rotation(a, j).dot(motion.rotation(b, j)) < 0) {
        ++flips;
        break;
      }
  }
  return flips;
}

}  // namespace dancepro::augment
