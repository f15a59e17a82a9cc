#include "dancepro/eval/beat_align.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

constexpr double kBailandoSmoothingSigma = 5.0;  // frames
constexpr int kAistMinimumOrder = 10;            // argrelextrema(order=10)
constexpr double kScipyTruncate = 4.0;

std::size_t check_frames(std::span<const Eigen::Vector3d> positions, int joint_count,
                         std::span<const int> joints) {
  if (joint_count <= 0 || positions.size() % static_cast<std::size_t>(joint_count) != 0)
    throw Error("beat align: " + std::to_string(positions.size()) +
                " positions are not whole frames of " + std::to_string(joint_count) + " joints");
  const std::size_t frames = positions.size() / static_cast<std::size_t>(joint_count);
  if (frames < 2) throw Error("beat align: need at least 2 frames");
  if (joints.empty()) throw Error("beat align: no joints selected");
  for (const int j : joints)
    if (j < 0 || j >= joint_count)
      throw Error("beat align: joint " + std::to_string(j) + " outside " + std::to_string(joint_count));
  return frames;
}

// Σ_j ‖p_{t+1,j} − p_{t,j}‖ for t = 0 … T−2.
std::vector<double> summed_speed(std::span<const Eigen::Vector3d> positions, int joint_count,
                                 std::span<const int> joints, std::size_t frames) {
  std::vector<double> speed(frames - 1);
  const auto stride = static_cast<std::size_t>(joint_count);
  for (std::size_t t = 0; t + 1 < frames; ++t) {
    double sum = 0;
    for (const int j : joints)
      sum += (positions[(t + 1) * stride + static_cast<std::size_t>(j)] -
              positions[t * stride + static_cast<std::size_t>(j)]).norm();
    speed[t] = sum;
  }
  return speed;
}

// scipy.signal.argrelextrema(x, np.less, order, mode='clip'): x[i] < x[clip(i ± k)] for every
// k = 1 … order. Clipping compares an end sample with itself, so the ends are never minima.
std::vector<int> strict_local_minima(std::span<const double> x, int order) {
  std::vector<int> minima;
  const auto n = static_cast<long>(x.size());
  for (long i = 0; i < n; ++i) {
    bool is_minimum = true;
    for (long k = 1; k <= order && is_minimum; ++k) {
      const double before = x[static_cast<std::size_t>(std::max(i - k, 0L))];
      const double after = x[static_cast<std::size_t>(std::min(i + k, n - 1))];
      is_minimum = x[static_cast<std::size_t>(i)] < before && x[static_cast<std::size_t>(i)] < after;
    }
    if (is_minimum) minima.push_back(static_cast<int>(i));
  }
  return minima;
}

// Index into [0, n) under scipy's 'reflect' extension (d c b a | a b c d | d c b a), which has
// period 2n.
long reflect_index(long i, long n) {
  const long period = 2 * n;
  long m = i % period;
  if (m < 0) m += period;
  return m < n ? m : period - 1 - m;
}

double nearest_distance(int frame, std::span<const int> beats) {
  double best = std::numeric_limits<double>::infinity();
  for (const int b : beats) best = std::min(best, std::abs(static_cast<double>(frame - b)));
  return best;
}

}  // namespace

std::vector<double> gaussian_filter_reflect(std::span<const double> x, double sigma) {
  if (!(sigma > 0)) throw Error("gaussian filter: sigma must be positive");
  const long radius = static_cast<long>(kScipyTruncate * sigma + 0.5);
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  double total = 0;
  for (long k = -radius; k <= radius; ++k) {
    const double value = std::exp(-0.5 * static_cast<double>(k * k) / (sigma * sigma));
    kernel[static_cast<std::size_t>(k + radius)] = value;
    total += value;
  }
  for (double& value : kernel) value /= total;

  const auto n = static_cast<long>(x.size());
  std::vector<double> y(x.size(), 0.0);
  for (long i = 0; i < n; ++i) {
    double sum = 0;
    for (long k = -radius; k <= radius; ++k)
      sum += kernel[static_cast<std::size_t>(k + radius)] * x[static_cast<std::size_t>(reflect_index(i + k, n))];
    y[static_cast<std::size_t>(i)] = sum;
  }
  return y;
}

std::vector<int> motion_beats(std::span<const Eigen::Vector3d> positions, int joint_count,
                              std::span<const int> joints, BeatAlignVariant variant) {
  const std::size_t frames = check_frames(positions, joint_count, joints);
  std::vector<double> speed = summed_speed(positions, joint_count, joints, frames);
  if (variant == BeatAlignVariant::Bailando) {
    // Speed sample t is the step from frame t to t+1, so a minimum at t is reported as frame t.
    for (double& s : speed) s /= static_cast<double>(joints.size());
    return strict_local_minima(gaussian_filter_reflect(speed, kBailandoSmoothingSigma), 1);
  }
  // AIST++ keeps the envelope at frame resolution: e_0 = 0 and e_t is the step into frame t.
  speed.insert(speed.begin(), 0.0);
  return strict_local_minima(speed, kAistMinimumOrder);
}

double beat_align_score(std::span<const int> music_beats, std::span<const int> kinematic_beats,
                        int motion_frames, BeatAlignVariant variant, double sigma) {
  if (!(sigma > 0)) throw Error("beat align: sigma must be positive");
  if (motion_frames < 2) throw Error("beat align: need at least 2 frames");
  const auto score = [sigma](double distance) { return std::exp(-distance * distance / (2 * sigma * sigma)); };

  if (variant == BeatAlignVariant::Bailando) {
    // Bailando cuts the music's beat track to the T − 1 speed samples before reading the beats.
    std::vector<int> inside;
    for (const int b : music_beats)
      if (b >= 0 && b < motion_frames - 1) inside.push_back(b);
    if (inside.empty()) throw Error("beat align: no music beat inside the dance's frames");
    if (kinematic_beats.empty()) return 0.0;
    double sum = 0;
    for (const int b : inside) sum += score(nearest_distance(b, kinematic_beats));
    return sum / static_cast<double>(inside.size());
  }

  std::vector<int> inside;
  for (const int b : music_beats)
    if (b >= 0 && b < motion_frames) inside.push_back(b);
  if (kinematic_beats.empty() || inside.empty()) return 0.0;
  double sum = 0;
  for (const int m : kinematic_beats) sum += score(nearest_distance(m, inside));
  return sum / static_cast<double>(kinematic_beats.size());
}

}  // namespace dancepro::eval
