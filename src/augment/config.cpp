// The augment config's schema, its enum choices and its range checks.
#include "dancepro/augment/config.hpp"

#include <cmath>

#include "dancepro/io/error.hpp"

namespace dancepro::augment {

io::ConfigSchema augment_config_schema(AugmentConfig& c) {
  return {
      {"beats.threshold", &c.beats.threshold,
       "motion beat where some joint turns: min over joints of cos(turn) below this"},
      {"beats.min_gap", &c.beats.min_gap, "frames: a beat must follow the previous one by more"},
      {"keys.spacing", &c.keys.spacing, "frames per key point (the authors' beat_pad)"},
      {"keys.min_count", &c.keys.min_count, "at least this many key points (first and last frame included)"},
      {"spatial.enabled", &c.spatial.enabled, "blend limb and spine bones toward standing, then IK"},
      {"spatial.alpha", &c.spatial.alpha, "key-point weight = alpha*tanh(U(-3,3)) + beta"},
      {"spatial.beta", &c.spatial.beta, "the centre of the weights, and the side the sign trick splits at"},
      {"spatial.limb_joints", &c.spatial.limb_joints, "bones (named by child joint) blended toward -up"},
      {"spatial.spine_joints", &c.spatial.spine_joints, "bones (named by child joint) blended toward +up"},
      {"spatial.up", &c.spatial.up, "the skeleton's up axis"},
      {"ik.iterations", &c.ik.iterations, "Jacobian IK iterations per frame"},
      {"ik.damping", &c.ik.damping, "Jacobian IK damping (lambda = damping / 1.001)"},
      {"temporal.enabled", &c.temporal.enabled, "shift the inner key points and warp time"},
      {"temporal.alpha", &c.temporal.alpha, "frames: shift = alpha*tanh(U(-3,3)) + beta"},
      {"temporal.beta", &c.temporal.beta, "frames: the mean shift"},
      {"temporal.max_draws", &c.temporal.max_draws, "skip a dance whose shifts are rejected this often"},
      {"quirks", &c.quirks, "whose interpolation and checks to use (DESIGN 9)", {"dancepro", "authors"}},
      {"rng", &c.rng, "random stream: per-copy hashed seeds, or the authors' np.random.seed(seed+1000k+index)",
       {"dancepro", "numpy"}},
      {"bvh_decimals", &c.bvh_decimals, "digits after the point in the written BVH (the authors wrote 4)"},
  };
}

Quirks quirks_of(const AugmentConfig& config) {
  if (config.quirks == "dancepro") return Quirks::Dancepro;
  if (config.quirks == "authors") return Quirks::Authors;
  throw Error("quirks: '" + config.quirks + "' is not one of dancepro|authors");
}

RngStream rng_stream_of(const AugmentConfig& config) {
  if (config.rng == "dancepro") return RngStream::Dancepro;
  if (config.rng == "numpy") return RngStream::Numpy;
  throw Error("rng: '" + config.rng + "' is not one of dancepro|numpy");
}

void validate(const AugmentConfig& c) {
  const auto require = [](bool ok, const std::string& message) {
    if (!ok) throw Error("augment config: " + message);
  };
  require(std::isfinite(c.beats.threshold), "beats.threshold must be finite");
  require(c.beats.min_gap >= 0, "beats.min_gap must be >= 0");
  require(c.keys.spacing >= 1, "keys.spacing must be >= 1");
  require(c.keys.min_count >= 2, "keys.min_count must be >= 2 (the first and the last frame)");
  require(std::isfinite(c.spatial.alpha) && std::isfinite(c.spatial.beta),
          "spatial.alpha and spatial.beta must be finite");
  require(c.spatial.up.size() == 3, "spatial.up must have 3 components");
  require(std::hypot(c.spatial.up[0], c.spatial.up[1], c.spatial.up[2]) > 0,
          "spatial.up must not be zero");
  require(c.ik.iterations >= 0, "ik.iterations must be >= 0");
  require(std::isfinite(c.ik.damping) && c.ik.damping >= 0, "ik.damping must be >= 0");
  require(std::isfinite(c.temporal.alpha) && std::isfinite(c.temporal.beta),
          "temporal.alpha and temporal.beta must be finite");
  require(c.temporal.max_draws >= 1, "temporal.max_draws must be >= 1");
  require(c.bvh_decimals >= 0 && c.bvh_decimals <= 17, "bvh_decimals must be in 0..17");
  quirks_of(c);
  rng_stream_of(c);
}

}  // namespace dancepro::augment
