// How the align module takes a cost matrix: a read-only, row-major view of rows × cols values
// (float64 or float32), rows = motion frames i, columns = music frames j (DESIGN §5.5).
//
// The view may be a block of a larger matrix (its rows may be further apart than `cols`), which is
// how a batch padded to T̄ frames hands over its L × L block. Passing a column-major matrix makes
// Eigen copy it into a row-major temporary.
#pragma once

#include <Eigen/Core>

namespace dancepro::align {

template <class T>
using CostMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
template <class T>
using CostView = Eigen::Ref<const CostMatrix<T>>;

}  // namespace dancepro::align
