#include "dancepro/align/band.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::align {

Band square_band(std::int64_t radius) {
  if (radius < 0) throw Error("band radius must be >= 0, got " + std::to_string(radius));
  return {radius, radius};
}

Band librosa_band(double band_rad, std::int64_t rows, std::int64_t cols) {
  if (!(band_rad > 0.0 && band_rad <= 1.0))
    throw Error("band_rad must be in (0, 1], got " + std::to_string(band_rad));
  // np.round rounds half to even, which is nearbyint under the default rounding mode.
  const auto radius = static_cast<std::int64_t>(
      std::nearbyint(band_rad * static_cast<double>(std::min(rows, cols))));
  if (radius < 1)
    throw Error("band_rad " + std::to_string(band_rad) + " allows no cell of a " +
                std::to_string(rows) + " x " + std::to_string(cols) + " matrix");
  const std::int64_t off = std::llabs(rows - cols);
  if (rows < cols) return {radius - 1, radius - 1 + off};
  return {radius - 1 + off, radius - 1};
}

Band full_band(std::int64_t rows, std::int64_t cols) { return {rows - 1, cols - 1}; }

void check_band(const Band& band, std::int64_t rows, std::int64_t cols) {
  if (band.below < 0 || band.above < 0)
    throw Error("band radii must be >= 0, got below " + std::to_string(band.below) +
                ", above " + std::to_string(band.above));
  const std::int64_t end_offset = cols - rows;  // j − i at the end cell
  if (end_offset < -band.below || end_offset > band.above)
    throw Error("the band (below " + std::to_string(band.below) + ", above " +
                std::to_string(band.above) + ") excludes the end cell (" +
                std::to_string(rows - 1) + ", " + std::to_string(cols - 1) + ") of a " +
                std::to_string(rows) + " x " + std::to_string(cols) +
                " matrix: widen it to at least |rows - cols| = " +
                std::to_string(std::llabs(end_offset)) + " on that side");
}

ColumnRange allowed_columns(const Band& band, std::int64_t row, std::int64_t cols) {
  // Radii beyond the matrix mean "unbounded"; clamping them first keeps the sums in range.
  const std::int64_t below = std::min(band.below, row);
  const std::int64_t above = std::min(band.above, cols);
  return {row - below, std::min(cols - 1, row + above)};
}

}  // namespace dancepro::align
