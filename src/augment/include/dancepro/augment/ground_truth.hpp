// The ground-truth alignment of an amateur dance (DESIGN §5.3 step 8).
//
// gt_index[j] is the fractional AMATEUR frame at which professional (= music) frame j is
// performed: the inverse of the warp s = f(t). It is the form ../shared/data/amateur_val ships
// and `eval` compares with; gt_matrix is the authors' matrix form of the same thing.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

namespace dancepro::augment {

// The exact inverse of the warp through (k_n, k'_n): for k'_n <= j <= k'_{n+1},
// g(j) = k_n + (j − k'_n)·(k_{n+1} − k_n)/(k'_{n+1} − k'_n), with g(0) = 0 and g(T − 1) = T − 1.
// Strictly increasing; `knots` as from draw_shifts.
std::vector<double> gt_index(std::span<const int> key_frames, std::span<const double> knots,
                             int frames);

// The authors' route, operation by operation: τ_t = a·(b − s_t) + b·(s_t − a) from the warp
// sources (a = ⌊s_t⌋, b = ⌈s_t⌉; τ_t = a when a = b), then `anti_target` (a search pointer that is
// never reset; g(j) = j where no segment holds j), then `matrix()`'s in-place floor of the last
// value — which turns T − 1 − 1e−13 into T − 2 for some dances, as in three of the authors' 80.
// `floor_changed_last`, if given, is set to whether that floor changed the value.
std::vector<double> gt_index_authors(std::span<const double> sources,
                                     bool* floor_changed_last = nullptr);

// G ∈ R^{T×T}, rows = music frames j, columns = amateur frames: G[j, ⌊g⌋] = ⌈g⌉ − g and
// G[j, ⌈g⌉] = g − ⌊g⌋ (G[j, g] = 1 when g is whole). Rows sum to 1 and G·(0, 1, …, T−1)ᵀ = g.
// The authors' datasets use Gᵀ ([amateur, music]). Every g must lie in [0, T − 1].
Eigen::MatrixXd gt_matrix(std::span<const double> gt_index);

}  // namespace dancepro::augment
