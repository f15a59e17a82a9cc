// The paper's "W/O DTW" baseline (Table 2; DESIGN §6.2): for every music frame j, the motion frame
// of least cost, argmin_i C[i, j], chosen independently per column — no monotonicity, no
// continuity. (The paper takes the maximum of its attention; on a distance matrix that is the
// minimum.) The authors' code does not contain it (DESIGN §5.5).
#pragma once

#include <cstdint>
#include <vector>

#include "dancepro/align/cost_matrix.hpp"

namespace dancepro::align {

// One row index per column (cols entries), the first such row on ties. Throws dancepro::Error for
// an empty matrix or a NaN/inf cost.
std::vector<std::int64_t> best_row_per_column(CostView<double> cost);
std::vector<std::int64_t> best_row_per_column(CostView<float> cost);

}  // namespace dancepro::align
