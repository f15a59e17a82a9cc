// The additive attention mask of DESIGN §5.4 as a window of key offsets.
//
// The authors build a dense [T̄, T̄] mask M with M[i, j] = 0 inside the band and −1e5 outside,
// and for DanceEnc pool it to latent resolution (M₃ = 8·avgpool₂³(M)). Both depend only on the
// offset j − i, so dancepro keeps one row of them: the offsets of a window and the exact
// additive value of each, plus the constant value every offset beyond the window has. Band
// attention (band_attention.hpp) scores only the window and treats everything beyond it as
// excluded; the beyond value is ≤ −1e5 and its softmax weight underflows to exactly 0 in float32
// whenever a query has a key inside the window that is not padding.
#pragma once

#include <span>
#include <vector>

#include "dancepro/nn/network_config.hpp"

namespace dancepro::nn {

struct AttentionBand {
  int first_offset = 0;         // offset j − i of window slot 0 (≤ 0)
  std::vector<float> values;    // additive score of slot w, i.e. of offset first_offset + w
  double beyond_value = -1e5;   // the mask value of every offset outside the window

  int window() const { return static_cast<int>(values.size()); }
  int last_offset() const { return first_offset + window() - 1; }
};

// The full-resolution band: offsets [−δ, δ−1] (the code's `make_attn_mask`) or, with
// band_symmetric, [−(δ−1), δ−1] (Eq. 4: |i − j| < δ); all values 0, beyond = mask_value.
AttentionBand full_resolution_band(const AttentionConfig& config);

// The band after the encoder's downsampling: for each stride s, M ← s·avgpool_s(M) over s×s
// blocks (the authors' `avg_pool(·)·2` per level), so one latent entry is the sum of its
// F×F block divided by F (F = Π s). The window grows to every latent offset whose block touches
// the old window. For the defaults (δ = 50, strides 2,2,2) that is offsets [−7, 7]: 0 for
// |k| ≤ 5, −187,500 at −6, −262,500 at +6, −762,500 at −7, −787,500 at +7, and −800,000 beyond.
// Exact for sequence lengths that are multiples of F (the encoder requires this).
AttentionBand pooled_band(const AttentionBand& band, std::span<const int> strides);

}  // namespace dancepro::nn
