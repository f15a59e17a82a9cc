// Discrete Fourier transforms of real signals through FFTW, of one size per object.
//
// RealFft: one signal in double precision, forward and inverse (the tempogram's autocorrelation,
// which librosa computes in float64 too).
// RealFftPair: two signals a, b at once in single precision, as one complex FFT of z = a + i·b,
// giving their power spectra — the STFT's workhorse. Single-precision complex FFTs are FFTW's
// fastest here (8 lanes of AVX, and its FFTW_ESTIMATE plan is good, unlike its float r2c one):
// two frames cost less than one double r2c.
//
// Plans are made once per size, kind and precision for the whole process, with FFTW_ESTIMATE
// (deterministic: the same plan, hence the same bits, on every run; no measuring at start-up), and
// are shared by every object of that size. Planning runs under a mutex because FFTW's planner is
// not thread-safe; executing is (new-array execute on the buffers each object owns). So: one
// object per thread, as many threads as you like.
#pragma once

#include <complex>
#include <memory>
#include <span>

struct fftw_plan_s;
struct fftwf_plan_s;

namespace dancepro::audio {

// Memory from fftw_malloc — SIMD-aligned, as FFTW's new-array execution requires of every buffer
// a plan is executed on — returned with fftw_free.
struct FftwFree {
  void operator()(void* memory) const noexcept;
};
template <class T>
using FftwBuffer = std::unique_ptr<T[], FftwFree>;

class RealFft {
 public:
  // `size` ≥ 1 points; sizes with small prime factors are fastest.
  explicit RealFft(int size);

  int size() const { return size_; }
  int bins() const { return size_ / 2 + 1; }

  // The size() real samples that forward() transforms (and inverse() writes).
  std::span<double> signal() { return {signal_.get(), static_cast<std::size_t>(size_)}; }
  // The bins() complex coefficients that forward() writes (and inverse() reads).
  std::span<std::complex<double>> spectrum() {
    return {spectrum_.get(), static_cast<std::size_t>(bins())};
  }

  // spectrum()[k] = Σ_n signal()[n] · e^{−2πi·kn/size} (unnormalised). signal() is kept.
  void forward();
  // signal()[n] = Σ_k spectrum()[k] · e^{+2πi·kn/size} over all size() bins, the missing half
  // taken as the conjugate mirror (unnormalised: inverse(forward(x)) = size · x). Overwrites
  // spectrum().
  void inverse();

 private:
  int size_;
  FftwBuffer<double> signal_;
  FftwBuffer<std::complex<double>> spectrum_;
  fftw_plan_s* forward_plan_;
  fftw_plan_s* inverse_plan_;
};

class RealFftPair {
 public:
  // `size` ≥ 2 points, even.
  explicit RealFftPair(int size);

  int size() const { return size_; }
  int bins() const { return size_ / 2 + 1; }

  // The size() points of z: signal a in the real parts, signal b in the imaginary parts.
  std::span<std::complex<float>> signals() {
    return {signals_.get(), static_cast<std::size_t>(size_)};
  }

  // Transforms z and writes |A[k]|² and |B[k]|² for k < bins(), where, from Z = DFT(z),
  // A[k] = (Z[k] + conj Z[N−k])/2 and B[k] = (Z[k] − conj Z[N−k])/(2i) are the spectra of a and b.
  // Overwrites nothing of signals().
  void power_spectra(float* power_a, float* power_b);

 private:
  int size_;
  FftwBuffer<std::complex<float>> signals_;
  FftwBuffer<std::complex<float>> spectrum_;
  fftwf_plan_s* plan_;
};

}  // namespace dancepro::audio
