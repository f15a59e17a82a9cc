// Float tolerances derived from the computation, not from what one CPU printed (issue 16).
//
// LibTorch, oneDNN and OpenBLAS pick kernels per CPU (AVX2 or AVX-512, FMA, blocking, threads):
// the same float32 expression may be summed in another order on another machine. The bound
// used throughout the suites is Higham's (Accuracy and Stability of Numerical Algorithms, 2nd
// ed., §3.1, §4.2): a sum of n terms, in any order, with or without FMA, is within
//     γ_n · Σ|terms|,   γ_n = n·u / (1 − n·u),
// of the exact sum, u the unit roundoff (2^-24 in float32, 2^-53 in float64; ε = 2u is the
// machine epsilon). Two evaluations in different orders are therefore within 2·γ_n·Σ|terms| of
// each other; a float32 result against a float64 reference within γ_n·Σ|terms| (plus the
// reference's own, negligible, error).
//
// Where Σ|terms| is cheap to know (positive terms, a tensor of absolute values, a hand-made
// input) the tests use it and the bound is strict. Through a network it is not known, and the
// tests take the magnitude of the result instead, one γ term per chained reduction (the
// first-order model: an error reaches the result with a gain of about one, as through the
// normalised, Kaiming-initialised layers built here). That is not a worst case for sums that
// cancel, but it exceeds the statistical rounding error of a random-sign sum of n terms,
// u·√(n/2)·|sum|, by a factor √(2n), and a blocked or pairwise kernel's by more. The comment at
// each use says which magnitude it takes.
#pragma once

#include <cmath>
#include <initializer_list>

namespace dancepro::test {

inline constexpr double kFloat32Roundoff = 0x1p-24;  // u = FLT_EPSILON / 2
inline constexpr double kFloat64Roundoff = 0x1p-53;  // u = DBL_EPSILON / 2

// γ_n: the relative bound on a sum (or dot product) of n terms.
constexpr double gamma_n(double n, double roundoff = kFloat32Roundoff) {
  return n * roundoff / (1 - n * roundoff);
}

// |result − exact| for one evaluation that chains reductions of the given lengths, each summing
// terms of total magnitude about `magnitude` (Σ|terms| ≤ magnitude).
constexpr double rounding_bound(double magnitude, std::initializer_list<double> reduction_lengths,
                                double roundoff = kFloat32Roundoff) {
  double bound = 0;
  for (const double n : reduction_lengths) bound += gamma_n(n, roundoff) * magnitude;
  return bound;
}

// |a − b| for two evaluations of the same computation in different orders (kernels, CPUs): each
// is within rounding_bound of the exact result.
constexpr double reordering_bound(double magnitude, std::initializer_list<double> reduction_lengths,
                                  double roundoff = kFloat32Roundoff) {
  return 2 * rounding_bound(magnitude, reduction_lengths, roundoff);
}

// FFTs (FFTW picks its codelets by CPU). Higham's bound for a radix-2 transform of size n:
// ‖ŷ − y‖₂ ≤ log2(n)·η / (1 − log2(n)·η) · ‖y‖₂, η = u + γ_4·(√2 + u) (twiddles within u),
// Theorem 24.2; mixed radices behave alike, with ⌈log2 n⌉ stages. A strict bound on every bin.
inline double fft_error_bound(double n, double spectrum_norm, double roundoff = kFloat32Roundoff) {
  double stages = 0;
  while ((1ull << static_cast<int>(stages)) < n) ++stages;
  const double eta = roundoff + gamma_n(4, roundoff) * (1.4142135623730951 + roundoff);
  return stages * eta / (1 - stages * eta) * spectrum_norm;
}

// The statistical size of one bin's FFT error: the errors of the log2(n) stages are independent
// and spread over the n bins (Higham §24.1; Schatzman, SIAM J. Sci. Comput. 17, 1996), so a bin
// errs by about u·√(log2 n)·‖frame‖₂ (Parseval: ‖y‖₂ = √n·‖frame‖₂). Not a bound: the
// parity requirements against librosa (0.01 dB, 1e-4 of the mel power) are checked against it.
inline double fft_bin_error_estimate(double n, double frame_norm, double roundoff = kFloat32Roundoff) {
  double stages = 0;
  while ((1ull << static_cast<int>(stages)) < n) ++stages;
  return roundoff * std::sqrt(stages) * frame_norm;
}

}  // namespace dancepro::test
