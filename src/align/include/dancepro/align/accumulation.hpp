// The number type DTW accumulates its cost in, on the CPU and on the GPU (DESIGN §9, `--dtype`).
#pragma once

namespace dancepro::align {

// float64 is dancepro's default; float32 is what the authors did (their cost array is
// np.zeros_like of a float32 distance). The paths agree on every golden case.
enum class Accumulation { Float64, Float32 };

}  // namespace dancepro::align
